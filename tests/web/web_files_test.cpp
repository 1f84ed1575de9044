// The browser surface's file route (osc/web_files.hpp): the page's own files served as they are (compared
// with the bytes on disk), and everything else refused with a status and a reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <versor/osc/web_files.hpp>

namespace {

namespace fs = std::filesystem;
using versor::osc::web_file;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder of this process's own, removed at the end.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("versor-web-files-" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir / "page" / "sub");
    std::ofstream(dir / "page" / "index.html") << "<!doctype html>";
    std::ofstream(dir / "page" / "sub" / "index.html") << "sub";
    std::ofstream(dir / "page" / "run.sh") << "#!/bin/sh";
    std::ofstream(dir / "page" / ".secret.txt") << "hidden";
    std::ofstream(dir / "outside.txt") << "outside";
    fs::create_symlink(dir / "outside.txt", dir / "page" / "link.txt");
  }
  ~Scratch() { fs::remove_all(dir); }
};

TEST(WebFiles, ThePagesFilesAsTheyAreOnDisk) {
  const fs::path root = VERSOR_WEB_DIR;
  for (const char* index : {"", "/"}) {
    const auto f = web_file(root, index);
    EXPECT_EQ(f.status, 200) << index;
    EXPECT_EQ(f.type, "text/html; charset=utf-8");
    EXPECT_EQ(f.body, bytes(root / "index.html"));
  }
  for (const auto& [name, type] : {std::pair{"app.js", "text/javascript; charset=utf-8"},
                                   std::pair{"style.css", "text/css; charset=utf-8"}}) {
    const auto f = web_file(root, std::string("/") + name);
    EXPECT_EQ(f.status, 200) << name;
    EXPECT_EQ(f.type, type);
    EXPECT_EQ(f.body, bytes(root / name));
  }
}

TEST(WebFiles, AFolderIsItsIndex) {
  Scratch s;
  const auto f = web_file(s.dir / "page", "/sub/");
  EXPECT_EQ(f.status, 200);
  EXPECT_EQ(f.body, "sub");
}

TEST(WebFiles, NothingOutsideTheFolderNorHiddenNorOfAnotherType) {
  Scratch s;
  const fs::path root = s.dir / "page";
  struct Case {
    const char* path;
    int status;
    const char* why;
  };
  for (const Case& c : {Case{"/../outside.txt", 403, "not a file name of the page: .."},
                        Case{"/sub/../../outside.txt", 403, "not a file name of the page: .."},
                        Case{"/.secret.txt", 403, "not a file name of the page: .secret.txt"},
                        Case{"/a b.txt", 403, "not a file name of the page: a b.txt"},
                        Case{"/link.txt", 403, "outside the browser surface's folder"},
                        Case{"/run.sh", 403, "not a type of file the page is made of: .sh"},
                        Case{"/nothing.js", 404, "no such file of the page"}}) {
    const auto f = web_file(root, c.path);
    EXPECT_EQ(f.status, c.status) << c.path;
    const auto j = nlohmann::json::parse(f.body);
    EXPECT_EQ(j["ERROR"], c.why) << c.path;
    EXPECT_EQ(j["PATH"], std::string("/web") + c.path);
  }
}

TEST(WebFiles, AMissingFolderIsSaid) {
  const auto f = web_file("/nonexistent-versor-web", "/");
  EXPECT_EQ(f.status, 404);
  EXPECT_NE(f.body.find("the browser surface's folder is missing: /nonexistent-versor-web"), std::string::npos);
}

}  // namespace
