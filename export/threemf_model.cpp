#include "threemf_model.h"

#include <cmath>

#include "millimetres_per_3mf_unit.h"
#include "read_text.h"
#include "xml_tags.h"
#include "screwmesh/geom/vec.h"

namespace screwmesh::export_ {
namespace {

struct Parser {
  const std::string& where;
  const ReadLimits& limits;
  ThreeMfModel model;
  ThreeMfObject* object = nullptr;          // the <object> open
  std::vector<geom::Vec3>* group = nullptr;  // the <basematerials> or <colorgroup> open
  std::size_t vertices = 0, triangles = 0;

  // "<name" of a tag, for messages. Built by appending: GCC 12 warns falsely (-Wrestrict) on
  // "<" + std::string.
  static std::string tag(const XmlTag& t) {
    std::string s = "<";
    s += t.name;
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const { throw core::InputError(where, "3MF model: " + why); }

  std::string_view required(const XmlTag& t, std::string_view name) const {
    const auto v = xml_attribute(t.text, name);
    if (!v) fail(tag(t) + "> without " + std::string(name));
    return *v;
  }
  double real(const XmlTag& t, std::string_view name) const {
    const auto v = parse_float_number(required(t, name));
    if (!v) fail(tag(t) + "> " + std::string(name) + " is not a finite number");
    return *v;
  }
  std::int64_t integer(const XmlTag& t, std::string_view name) const {
    const auto v = parse_integer(required(t, name));
    if (!v) fail(tag(t) + "> " + std::string(name) + " is not an integer");
    return *v;
  }
  std::uint64_t id(const XmlTag& t, std::string_view name) const {
    const std::int64_t v = integer(t, name);
    if (v < 0) fail(tag(t) + "> " + std::string(name) + " is negative");
    return std::uint64_t(v);
  }

  // "m00 m01 m02 m10 m11 m12 m20 m21 m22 m30 m31 m32": row vectors in 3MF, column vectors here.
  geom::Mat4 transform(const XmlTag& t) const {
    geom::Mat4 m = geom::Mat4::Identity();
    const auto text = xml_attribute(t.text, "transform");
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

  void colour(const XmlTag& t, std::string_view attribute) {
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

  void vertex(const XmlTag& t) {
    check_budget(vertices, 1, limits.vertices, "vertices", where);
    object->mesh.vertices.emplace_back(real(t, "x"), real(t, "y"), real(t, "z"));
    ++vertices;
  }

  void triangle(const XmlTag& t) {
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

  void start(const XmlTag& t) {
    if (t.name == "object") {
      const std::uint64_t i = id(t, "id");
      const auto [it, fresh] = model.objects.try_emplace(i);
      if (!fresh) fail("two objects with id " + std::to_string(i));
      object = &it->second;
      if (const auto name = xml_attribute(t.text, "name")) object->name = xml_decoded(*name);
      if (xml_attribute(t.text, "pid")) object->pid = integer(t, "pid"), object->pindex = xml_attribute(t.text, "pindex") ? integer(t, "pindex") : 0;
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

  void end(const XmlTag& t) {
    if (t.name == "object") object = nullptr;
    if (t.name == "basematerials" || t.name == "colorgroup") group = nullptr;
  }
};

}  // namespace

ThreeMfModel parse_3mf_model(std::string_view text, const std::string& where, const ReadLimits& limits) {
  Parser p{where, limits, {}};
  std::size_t at = 0;
  bool cut_off = false;
  const auto root = next_tag(text, at, &cut_off);
  if (!root || root->is_end || root->name != "model") p.fail("the model part does not start with <model>");
  if (const auto unit = xml_attribute(root->text, "unit")) {  // absent: millimetres, the specification's default
    const auto mm = millimetres_per_3mf_unit(*unit);
    if (!mm) p.fail(std::string("unknown 3MF unit '") + std::string(unit->substr(0, 40)) + "'");
    p.model.millimetres_per_unit = *mm;
  }
  while (const auto t = next_tag(text, at, &cut_off)) {
    if (t->is_end) p.end(*t);
    else {
      p.start(*t);
      if (t->is_empty) p.end(*t);
    }
  }
  if (cut_off) p.fail("a tag is cut off (the model part is truncated)");
  return std::move(p.model);
}

}  // namespace screwmesh::export_
