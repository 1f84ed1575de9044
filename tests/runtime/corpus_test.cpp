// The parser and evaluator over the corpus (tests/runtime/corpus, also the fuzzer's seeds): nothing
// crashes; files named ok_* evaluate, err_* fail with a formatted message. Built with the normal compiler.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "versor/ga/runtime/evaluator.hpp"
#include "versor/ga/runtime/format.hpp"

namespace {
using namespace versor::ga::runtime;

TEST(Corpus, EveryInputEvaluatesOrFailsCleanly) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VERSOR_CORPUS_DIR)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string src = text.str();
    const std::string name = entry.path().filename().string();
    Session s;
    Value v;
    Error e;
    const bool ok = s.run(src, v, e);
    if (ok) {
      EXPECT_FALSE(to_json(v).empty());
    } else {
      const std::string msg = format_error(src, e);
      EXPECT_EQ(msg.rfind("error: ", 0), 0u) << name;
      EXPECT_FALSE(e.message.empty()) << name;
    }
    if (name.rfind("ok_", 0) == 0) {
      EXPECT_TRUE(ok) << name << ": " << format_error(src, e);
    }
    if (name.rfind("err_", 0) == 0) {
      EXPECT_FALSE(ok) << name;
    }
    ++files;
  }
  EXPECT_GE(files, 10);
}

}  // namespace
