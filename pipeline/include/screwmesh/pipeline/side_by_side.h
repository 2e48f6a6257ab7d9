#pragma once
// side_by_side: two independent pieces of work at once (TBB), failing as they would one after
// the other: when both throw, the first one's exception is the one that propagates, so that an
// error message never depends on which thread finished first.
#include <exception>

#include <tbb/parallel_invoke.h>

namespace screwmesh::pipeline {

template <class First, class Second>
void side_by_side(First&& first, Second&& second) {
  std::exception_ptr failed[2];
  tbb::parallel_invoke(
      [&] {
        try {
          first();
        } catch (...) {
          failed[0] = std::current_exception();
        }
      },
      [&] {
        try {
          second();
        } catch (...) {
          failed[1] = std::current_exception();
        }
      });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace screwmesh::pipeline
