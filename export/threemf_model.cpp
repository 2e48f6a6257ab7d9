#include "threemf_model.h"

#include <cmath>

#include "millimetres_per_3mf_unit.h"
#include "read_text.h"
#include "xml_elements.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {
namespace {

struct Parser final : XmlHandler {
  Parser(const std::string& where, const ReadLimits& limits) : where(where), limits(limits) {}
  const std::string& where;
  const ReadLimits& limits;
  ThreeMfModel model;
  ThreeMfObject* object = nullptr;          // the <object> open
  std::vector<geom::Vec3>* group = nullptr;  // the <basematerials> or <colorgroup> open
  std::size_t vertices = 0, triangles = 0;
  bool root_seen = false;

  // The element being read: its local name and attributes.
  struct Tag {
    std::string_view name;
    const XmlAttributes& attributes;
  };

  // "<name" of a tag, for messages. Built by appending: GCC 12 warns falsely (-Wrestrict) on
  // "<" + std::string.
  static std::string tag(const Tag& t) {
    std::string s = "<";
    s += t.name;
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const { throw core::InputError(where, "3MF model: " + why); }

  std::string_view required(const Tag& t, std::string_view name) const {
    const auto v = t.attributes[name];
    if (!v) fail(tag(t) + "> without " + std::string(name));
    return *v;
  }
  double real(const Tag& t, std::string_view name) const {
    const auto v = parse_float_number(required(t, name));
    if (!v) fail(tag(t) + "> " + std::string(name) + " is not a finite number");
    return *v;
  }
  std::int64_t integer(const Tag& t, std::string_view name) const {
    const auto v = parse_integer(required(t, name));
    if (!v) fail(tag(t) + "> " + std::string(name) + " is not an integer");
    return *v;
  }
  std::uint64_t id(const Tag& t, std::string_view name) const {
    const std::int64_t v = integer(t, name);
    if (v < 0) fail(tag(t) + "> " + std::string(name) + " is negative");
    return std::uint64_t(v);
  }

  // "m00 m01 m02 m10 m11 m12 m20 m21 m22 m30 m31 m32": row vectors in 3MF, column vectors here.
  geom::Mat4 transform(const Tag& t) const {
    geom::Mat4 m = geom::Mat4::Identity();
    const auto text = t.attributes["transform"];
    if (!text) return m;
    std::size_t at = 0;
    for (int i = 0; i < 12; ++i) {
      const auto v = parse_float_number(next_word(*text, at));
      if (!v) fail(tag(t) + "> transform is not 12 finite numbers");
      m(i % 3, i / 3) = *v;
    }
    if (!next_word(*text, at).empty()) fail(tag(t) + "> transform is not 12 numbers");
    return m;
  }

  void colour(const Tag& t, std::string_view attribute) {
    const std::string_view c = required(t, attribute);
    unsigned v[3] = {0, 0, 0};
    bool ok = c.size() >= 7 && c[0] == '#';
    for (int k = 0; ok && k < 3; ++k) {
      const std::optional<std::int64_t> x = [&]() -> std::optional<std::int64_t> {
        unsigned n = 0;
        for (char ch : c.substr(1 + 2 * k, 2)) {
          const int d = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : ch >= 'A' && ch <= 'F' ? ch - 'A' + 10 : -1;
          if (d < 0) return std::nullopt;
          n = 16 * n + unsigned(d);
        }
        return n;
      }();
      ok = ok && x;
      v[k] = unsigned(x.value_or(0));
    }
    if (!ok) fail(tag(t) + "> " + std::string(attribute) + " '" + std::string(c.substr(0, 20)) + "' is not #RRGGBB");
    group->push_back(geom::Vec3(v[0], v[1], v[2]) / 255.0);
  }

  void vertex(const Tag& t) {
    check_budget(vertices, 1, limits.vertices, "vertices", where);
    object->mesh.vertices.emplace_back(real(t, "x"), real(t, "y"), real(t, "z"));
    ++vertices;
  }

  void triangle(const Tag& t) {
    check_budget(triangles, 1, limits.triangles, "triangles", where);
    const auto n = std::int64_t(object->mesh.vertices.size());
    std::array<std::uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = integer(t, k == 0 ? "v1" : k == 1 ? "v2" : "v3");
      if (v < 0 || v >= n)
        fail("object '" + object->name + "' triangle " + std::to_string(object->mesh.triangles.size()) + ": vertex index " +
             std::to_string(v) + " out of range [0, " + std::to_string(n) + ")");
      tri[k] = std::uint32_t(v);
    }
    object->mesh.triangles.push_back(tri);
    ++triangles;
  }

  void start(std::string_view name, const XmlAttributes& attributes) override {
    const Tag t{name, attributes};
    if (!root_seen) {
      root_seen = true;
      model_root(t);
    } else if (t.name == "object") {
      const std::uint64_t i = id(t, "id");
      const auto [it, fresh] = model.objects.try_emplace(i);
      if (!fresh) fail("two objects with id " + std::to_string(i));
      object = &it->second;
      if (const auto n = attributes["name"]) object->name = *n;
      if (attributes["pid"]) object->pid = integer(t, "pid"), object->pindex = attributes["pindex"] ? integer(t, "pindex") : 0;
    } else if (t.name == "basematerials" || t.name == "colorgroup") {
      group = &model.colours[id(t, "id")];
    } else if (t.name == "base" && group) {
      colour(t, "displaycolor");
    } else if (t.name == "color" && group) {
      colour(t, "color");
    } else if (t.name == "vertex" && object) {
      vertex(t);
    } else if (t.name == "triangle" && object) {
      triangle(t);
    } else if (t.name == "component" && object) {
      object->components.push_back({id(t, "objectid"), transform(t)});
    } else if (t.name == "item") {
      model.build.push_back({id(t, "objectid"), transform(t)});
    }
  }

  void end(std::string_view name) override {
    if (name == "object") object = nullptr;
    if (name == "basematerials" || name == "colorgroup") group = nullptr;
  }

  // The root element: <model>, in the unit it names (absent: millimetres, the specification's default).
  void model_root(const Tag& t) {
    if (t.name != "model") fail("the model part does not start with <model>");
    if (const auto unit = t.attributes["unit"]) {
      const auto mm = millimetres_per_3mf_unit(*unit);
      if (!mm) fail(std::string("unknown 3MF unit '") + std::string(unit->substr(0, 40)) + "'");
      model.millimetres_per_unit = *mm;
    }
  }
};

}  // namespace

ThreeMfModel parse_3mf_model(std::string_view text, const std::string& where, const ReadLimits& limits) {
  Parser p(where, limits);
  if (const auto why = stream_xml(text, p)) p.fail(*why);
  if (!p.root_seen) p.fail("the model part does not start with <model>");
  return std::move(p.model);
}

}  // namespace screwmesh::export_
