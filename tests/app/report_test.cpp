// rheomap report as a reader meets it: the page of a run and of a sweep opened in a real headless
// browser (Debian's chromium), its screenshot looked at, its pictures and movie shown, every link
// resolving to a file.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <gtest/gtest.h>

#include "render/image.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out;
};
Result sh(const std::string& cmd) {
  FILE* f = ::popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  const int status = ::pclose(f);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
Result cli(const std::string& args) { return sh(std::string(RHEOMAP_BINARY) + " " + args); }

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("rheomap_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The page in the browser: its screenshot, and the DOM once its load handler ran.
struct Browsed {
  rheomap::render::Image screenshot;
  std::string dom;
};
Browsed browse(const fs::path& page) {
  const std::string chromium = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000 ";
  const fs::path shot = page.parent_path() / "screenshot.png";
  const Result s = sh(chromium + "--window-size=1280,1600 --screenshot=" + shot.string() + " file://" + page.string());
  EXPECT_TRUE(fs::exists(shot)) << "chromium (scripts/setup.sh installs it) made no screenshot: " << s.out;
  Browsed b;
  if (fs::exists(shot)) b.screenshot = rheomap::render::read_png(shot.string());
  b.dom = sh(chromium + "--dump-dom file://" + page.string() + " 2>/dev/null").out;
  return b;
}

// Every href and src of the page that is not inlined (data:) nor absolute: a file beside it.
void expect_links_resolve(const fs::path& page) {
  const std::string html = read(page);
  int links = 0;
  for (const std::string attr : {"href=\"", "src=\""})
    for (std::size_t at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1)) {
      const std::size_t from = at + attr.size(), to = html.find('"', from);
      const std::string target = html.substr(from, to - from);
      if (target.starts_with("data:")) continue;
      ++links;
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page << " links to " << target << ", which is not there";
    }
  EXPECT_GT(links, 0) << page;
}

}  // namespace

TEST(Report, ARunsPageShowsItsSummaryPicturesAndMovieInTheBrowser) {
  const fs::path dir = temp_dir("run");
  std::ofstream(dir / "scene.toml")
      << "[container]\nsize_m = [0.03, 0.006, 0.02]\n[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\ncycles = 4\n"
         "record_cycles = 2\n[particles]\ncount = 40\ndiameter_m = 0.002\n[output]\nframes_per_cycle = 8\n";
  const fs::path run = dir / "run";
  ASSERT_EQ(cli("run " + (dir / "scene.toml").string() + " --out " + run.string() + " --quiet").code, 0);
  ASSERT_EQ(cli("render " + run.string() + " --quiet --size 640x360").code, 0);  // snapshot and movie
  const Result r = cli("report " + run.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path page = run / "report.html";
  ASSERT_TRUE(fs::exists(page));
  const std::string html = read(page);
  EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);  // inside the page
  EXPECT_NE(html.find("<video id=\"movie\" controls preload=\"auto\" src=\"data:video/mp4;base64,"), std::string::npos);
  EXPECT_NE(html.find("Made by rheomap 0."), std::string::npos);  // its version and command
  expect_links_resolve(page);
  const Browsed b = browse(page);
  EXPECT_GT(b.screenshot.non_background_fraction(), 0.05) << "the page is blank";
  EXPECT_NE(b.dom.find("data-media=\"ok\""), std::string::npos) << "a picture or the movie did not load";
  // A folder that is neither a run nor a sweep is bad input, said.
  const Result bad = cli("report " + dir.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("neither a run folder"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

TEST(Report, ASweepsPageLinksEveryCellToItsPointsPage) {
  // A 2 x 2 sweep of 20-sphere runs.
  const fs::path dir = temp_dir("sweep");
  std::ofstream(dir / "scene.toml") << "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\ncycles = 3\nrecord_cycles = 1\n"
                                       "[particles]\ncount = 20\ndiameter_m = 0.002\n[output]\nframes_per_cycle = 4\n";
  std::ofstream(dir / "sweep.toml") << "base = \"scene.toml\"\n[grid]\n\"drive.amplitude_m\" = [0.001, 0.002]\n"
                                       "\"drive.frequency_hz\" = [30.0, 60.0]\n";
  const Result s = cli("sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "out").string() + " --quiet --jobs 2");
  ASSERT_EQ(s.code, 0) << s.out;
  const Result r = cli("report " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path page = dir / "out" / "report.html";
  const std::string html = read(page);
  for (const char* point : {"p000", "p001", "p002", "p003"}) {
    EXPECT_NE(html.find(std::string("<a href=\"") + point + "/report.html\">"), std::string::npos) << point;
    EXPECT_TRUE(fs::exists(dir / "out" / point / "report.html")) << point;
    expect_links_resolve(dir / "out" / point / "report.html");
  }
  EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);  // the maps inside it
  expect_links_resolve(page);
  const Browsed b = browse(page);
  EXPECT_GT(b.screenshot.non_background_fraction(), 0.05) << "the page is blank";
  EXPECT_NE(b.dom.find("data-media=\"ok\""), std::string::npos);
  fs::remove_all(dir);
}
