#include "screwmesh/core/error.h"

namespace screwmesh::core {

int exit_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::bad_input: return 2;
    case ErrorKind::invalid_mesh: return 3;
    case ErrorKind::output:
    case ErrorKind::internal: return 1;
  }
  return 1;  // not reached: every kind is a case above
}

int exit_code(const std::exception& e) {
  const auto* error = dynamic_cast<const Error*>(&e);
  return exit_code(error ? error->kind : ErrorKind::internal);
}

std::string one_line(std::string what, int exit_code) {
  if (what.empty()) what = exit_code == 2 ? "bad input (no reason given)" : "failed (no reason given)";
  for (char& c : what)
    if (c == '\n' || c == '\r') c = ' ';
  return what;
}

}  // namespace screwmesh::core
