// docs_cpp: runs every C++ block of README.md and docs/*.md (compiled from the pages by cpp_blocks_gen)
// and reports each value comment that the code contradicts, as page:line. Exit 1 on any failure: a
// block that throws, a program whose main fails, a value that is not the one written.
#include <cstdio>
#include <exception>

#include "doc_check.hpp"

int main() {
  using versor::docs::tally;
  int run = 0;
  for (const auto& b : versor::docs::blocks()) {
    try {
      b.run();
      ++run;
    } catch (const std::exception& e) {
      versor::docs::fail(b.page, b.line, std::string("the block throws: ") + e.what());
    } catch (...) {
      versor::docs::fail(b.page, b.line, "the block throws");
    }
  }
  std::fflush(stdout);
  std::printf("docs_cpp: %d C++ blocks run, %d value comments checked, %d failed; %d blocks marked not compiled\n", run,
              tally().checked, tally().failed, tally().left_out);
  return tally().failed == 0 && run > 0 ? 0 : 1;
}
