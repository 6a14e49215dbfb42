// tests/tools/docs/docs_browser_test.cpp: the site of `shadebook docs` in a real browser (Debian's
// chromium-headless-shell, through shadebook::browser): every page loads from file:// with no
// console error and no failed request, every internal link and anchor resolves, every image loads
// and has alternative text, searching finds every public function by its name and by the words
// of its summary, the pages work from the keyboard, and every copy button puts on the clipboard
// exactly what `shadebook export` prints. Screenshots of the index and of one family page are kept beside the test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "shadebook/browser/browser.hpp"
#include "shadebook/docs/docs.hpp"
#include "shadebook/harness/kernel.hpp"

namespace {

namespace fs = std::filesystem;
namespace b = shadebook::browser;
namespace h = shadebook::harness;
const fs::path kSource = SHADEBOOK_SOURCE_DIR;
const fs::path kSite = SHADEBOOK_DOCS_SITE;    // made by docs_cli_test (the ctest fixture docs_site)
const fs::path kShots = SHADEBOOK_DOCS_SHOTS;  // the screenshots, kept

std::string url_of(const fs::path& p) { return "file://" + fs::absolute(p).lexically_normal().string(); }

std::vector<fs::path> pages() {
  std::vector<fs::path> v;
  for (const auto& e : fs::recursive_directory_iterator(kSite))
    if (e.is_regular_file() && e.path().extension() == ".html") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

std::string problems(b::Page& p) {
  std::string out;
  for (const auto& m : p.console())
    if (m.level == "error" || m.level == "warning" || m.source == "exception")
      out += "console " + m.source + " " + m.level + ": " + m.text + " (" + m.url + ":" + std::to_string(m.line) + ")\n";
  for (const auto& f : p.failed_requests()) out += "failed request: " + f.url + ": " + f.error + "\n";
  return out;
}

void save(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

class Site : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ASSERT_TRUE(fs::exists(kSite / "index.html")) << kSite << ": run docs_cli_test first (ctest does)"; }
};

TEST_F(Site, EveryPageLoadsCleanlyAndEveryLinkAnchorAndImageResolves) {
  b::Browser br;
  b::Page p = br.new_page();
  std::map<std::string, std::set<std::string>> ids;  // page URL -> its ids
  std::vector<std::pair<std::string, std::string>> links;  // (from, to)
  std::size_t images = 0;
  for (const fs::path& file : pages()) {
    const std::string url = url_of(file);
    p.clear_logs();
    p.navigate(url);
    EXPECT_EQ(problems(p), "") << url;
    const auto got = p.evaluate(R"((() => ({
      ids: Array.from(document.querySelectorAll('[id]')).map(e => e.id),
      links: Array.from(document.querySelectorAll('a[href], link[href], script[src], img[src]')).map(e => e.href || e.src),
      images: Array.from(document.images).map(i => ({src: i.src, alt: i.getAttribute('alt'), ok: i.complete && i.naturalWidth > 0})),
      title: document.title, lang: document.documentElement.lang, h1: document.querySelectorAll('h1').length
    }))())");
    for (const auto& id : got["ids"]) ids[url].insert(id.get<std::string>());
    for (const auto& l : got["links"]) links.emplace_back(url, l.get<std::string>());
    for (const auto& im : got["images"]) {
      ++images;
      EXPECT_TRUE(im["ok"].get<bool>()) << url << ": the image " << im["src"] << " did not load";
      EXPECT_TRUE(im["alt"].is_string() && im["alt"].get<std::string>().size() > 10) << url << ": " << im["src"] << " has no alt text";
    }
    EXPECT_FALSE(got["title"].get<std::string>().empty()) << url;
    EXPECT_EQ(got["lang"], "en") << url;
    EXPECT_EQ(got["h1"], 1) << url;
  }
  EXPECT_GE(ids.size(), 28u);
  EXPECT_GE(images, 30u);
  std::size_t internal = 0;
  for (const auto& [from, to] : links) {
    if (to.rfind("file://", 0) != 0) {
      EXPECT_TRUE(to.rfind("https://", 0) == 0 || to.rfind("http://", 0) == 0) << from << " links to " << to;
      continue;
    }
    ++internal;
    const std::size_t hash = to.find('#'), query = to.find('?');
    const std::string doc = to.substr(0, std::min(hash, query));
    ASSERT_TRUE(fs::exists(doc.substr(7))) << from << " links to " << to << ": no such file";
    if (hash != std::string::npos && hash + 1 < to.size()) {
      ASSERT_TRUE(ids.count(doc)) << from << " links to an anchor in " << doc << ", which is not a page";
      EXPECT_TRUE(ids[doc].count(to.substr(hash + 1))) << from << " links to " << to << ": no such anchor";
    }
  }
  EXPECT_GT(internal, 1000u);
}

// Every public function is found by typing its name, and by typing two words of its summary.
TEST_F(Site, SearchingFindsEveryPublicFunction) {
  h::Library lib = h::scan_library((kSource / "glsl").string());
  std::map<std::string, std::string> summary;
  for (const h::Function* fn : lib.functions()) summary[fn->sig.name] = fn->contract.summary;
  ASSERT_GE(summary.size(), 75u);
  b::Browser br;
  b::Page p = br.new_page();
  p.navigate(url_of(kSite / "index.html"));
  const std::string search = R"((query, name) => {
    const q = document.getElementById('q');
    q.value = query;
    q.dispatchEvent(new Event('input', {bubbles: true}));
    const shown = Array.from(document.querySelectorAll('#functions li[data-search]')).filter(li => li.offsetParent !== null);
    return {found: shown.some(li => li.querySelector('a').hash === '#' + name), shown: shown.length,
            status: document.getElementById('search-status').textContent};
  })";
  for (const auto& [name, text] : summary) {
    auto r = p.evaluate("(" + search + ")(" + nlohmann::json(name).dump() + ", " + nlohmann::json(name).dump() + ")");
    EXPECT_TRUE(r["found"].get<bool>()) << "searching for " << name << " does not show it: " << r.dump();
    // Two words of its summary, as someone who does not know the name would type them.
    std::istringstream ws(text);
    std::vector<std::string> words;
    for (std::string w; ws >> w;)
      if (w.size() >= 5 && std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isalpha(c); })) words.push_back(w);
    ASSERT_GE(words.size(), 1u) << name << ": " << text;
    const std::string two = words[0] + (words.size() > 1 ? " " + words[1] : "");
    r = p.evaluate("(" + search + ")(" + nlohmann::json(two).dump() + ", " + nlohmann::json(name).dump() + ")");
    EXPECT_TRUE(r["found"].get<bool>()) << "searching for '" << two << "' does not show " << name << ": " << r.dump();
  }
  auto none = p.evaluate("(" + search + ")('xyzzy plugh', 'sb_lerp')");
  EXPECT_EQ(none["shown"], 0);
  EXPECT_FALSE(p.evaluate("document.getElementById('no-match').hidden").get<bool>());
  // From any other page the search box leads to the index, filtered.
  p.navigate(url_of(kSite / "index.html") + "?q=smootherstep");
  auto r = p.evaluate("(() => Array.from(document.querySelectorAll('#functions li[data-search]'))"
                      ".filter(li => li.offsetParent !== null).map(li => li.querySelector('a').hash))()");
  EXPECT_EQ(r, nlohmann::json::parse(R"(["#sb_smootherstep"])")) << r.dump();
  EXPECT_EQ(problems(p), "");
}

// Without a mouse: Tab reaches the skip link first, '/' focuses the search box, typing filters,
// Enter moves to the first result, and following it with Enter opens the function's page.
TEST_F(Site, PagesWorkFromTheKeyboard) {
  b::Browser br;
  b::Page p = br.new_page();
  p.navigate(url_of(kSite / "interpolation/smoothstep.html"));
  auto key = [&](const std::string& k, const std::string& code, int vk, const std::string& text = "") {
    nlohmann::json down{{"type", text.empty() ? "rawKeyDown" : "keyDown"}, {"key", k}, {"code", code}, {"windowsVirtualKeyCode", vk}};
    if (!text.empty()) down["text"] = text;
    p.call("Input.dispatchKeyEvent", down);
    p.call("Input.dispatchKeyEvent", {{"type", "keyUp"}, {"key", k}, {"code", code}, {"windowsVirtualKeyCode", vk}});
  };
  key("Tab", "Tab", 9);
  EXPECT_EQ(p.evaluate("document.activeElement.className"), "skip");
  p.navigate(url_of(kSite / "index.html"));
  key("/", "Slash", 191, "/");
  EXPECT_EQ(p.evaluate("document.activeElement.id"), "q");
  p.call("Input.insertText", {{"text", "catmull centripetal"}});
  EXPECT_EQ(p.evaluate("document.getElementById('q').value"), "catmull centripetal");
  const std::uint64_t mark = p.load_mark();
  key("Enter", "Enter", 13, "\r");
  EXPECT_EQ(p.evaluate("document.activeElement.hash"), "#sb_catmullRomCentripetal");
  key("Enter", "Enter", 13, "\r");
  p.wait_for_load(mark);
  EXPECT_NE(p.evaluate("location.href").get<std::string>().find("interpolation/catmull_rom.html#sb_catmullRomCentripetal"),
            std::string::npos);
  // Nothing on the pages needs a mouse: every control is a link, a button, a form field or a summary.
  EXPECT_EQ(p.evaluate("document.querySelectorAll('[onclick], [onmousedown], div[tabindex], span[tabindex]').length"), 0);
  EXPECT_EQ(problems(p), "");
}

TEST_F(Site, ScreenshotsOfTheIndexAndOfAFamilyPage) {
  b::Browser br;
  b::Page p = br.new_page();
  p.set_viewport(1200, 900);
  for (const auto& [page, shot] : std::vector<std::pair<std::string, std::string>>{
           {"index.html", "index.png"}, {"interpolation/smoothstep.html", "smoothstep.png"}}) {
    p.navigate(url_of(kSite / page));
    const std::string png = p.screenshot(true);
    ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << page;
    EXPECT_GT(png.size(), 50000u) << page;
    save(kShots / shot, png);
  }
  std::printf("screenshots: %s\n", kShots.string().c_str());
}

// What `shadebook export ARGS` prints on stdout.
std::string export_output(const std::string& args) {
  std::string out;
  FILE* f = ::popen(("'" SHADEBOOK_EXE "' export " + args + " 2>/dev/null").c_str(), "r");
  if (f == nullptr) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  ::pclose(f);
  return out;
}

// The copy-ready blocks of the site `shadebook docs` made: every target's copy button of a family
// page puts on the clipboard exactly what `shadebook export --target T NAME` prints.
TEST_F(Site, EveryCopyButtonYieldsTheExportText) {
  b::Browser br;
  b::Page p = br.new_page();
  br.call("Browser.grantPermissions", {{"permissions", {"clipboardReadWrite", "clipboardSanitizedWrite"}}});
  p.navigate(url_of(kSite / "interpolation/lerp.html"));
  const std::string ids = p.evaluate("[...document.querySelectorAll(\"button[data-copy^='export-sb_lerp-']\")]"
                                     ".map(b => b.getAttribute('data-copy')).join(' ')");
  std::istringstream words(ids);
  int buttons = 0;
  for (std::string id; words >> id; ++buttons) {
    const std::string target = id.substr(std::string("export-sb_lerp-").size());
    const std::string sel = "button[data-copy='" + id + "']";
    p.evaluate("document.getElementById('" + id + "').closest('details').open = true");
    p.click(sel);
    p.evaluate("new Promise(r => { const t = () => document.querySelector(\"" + sel +
               "\").getAttribute('data-copied') ? r(1) : setTimeout(t, 10); t(); })");
    EXPECT_EQ(p.evaluate("document.querySelector(\"" + sel + "\").getAttribute('data-copied')"), "yes") << id;
    const std::string expected = export_output("--target " + target + " sb_lerp");
    ASSERT_FALSE(expected.empty()) << "shadebook export --target " << target << " sb_lerp printed nothing";
    EXPECT_EQ(p.evaluate("navigator.clipboard.readText()"), expected) << id;
  }
  EXPECT_EQ(buttons, 7) << "sb_lerp claims all seven targets: " << ids;
  EXPECT_EQ(problems(p), "");
}

}  // namespace
