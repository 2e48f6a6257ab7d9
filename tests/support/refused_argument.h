#pragma once
// refused_argument: the argument an InputError names when a call refuses its input.
#include <string>

#include "screwmesh/core/error.h"

namespace screwmesh::test {

// Runs call(); returns the field of the core::InputError it throws, or "(accepted)" when it
// throws none (any other exception propagates, so the test fails on it).
template <class Call>
std::string refused_argument(Call&& call) {
  try {
    call();
  } catch (const core::InputError& e) {
    return e.field_path;
  }
  return "(accepted)";
}

}  // namespace screwmesh::test
