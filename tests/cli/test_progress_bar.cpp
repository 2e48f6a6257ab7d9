// The progress bar stays silent where nobody watches: off a terminal (as under ctest) or when
// not wanted it never asks for its state, however long the work takes. Drawing on a terminal is
// tested through `screwmesh run` under a pseudo-terminal (RunProgress.DrawnOnATerminalOnly).
#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "progress_bar.h"

namespace screwmesh::cli {
namespace {

TEST(ProgressBar, NeverDrawsWhenUnwantedOrOffATerminal) {
  if (::isatty(STDERR_FILENO)) GTEST_SKIP() << "stderr is a terminal: the wanted bar draws by design";
  int asked = 0;
  {
    const auto state = [&] {
      ++asked;
      return Progress{0.5, ""};
    };
    ProgressBar unwanted("test", false, state), off_terminal("test", true, state);
    unwanted.tick(), off_terminal.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // past the first second
    unwanted.tick(), off_terminal.tick();
  }
  EXPECT_EQ(asked, 0);
}

}  // namespace
}  // namespace screwmesh::cli
