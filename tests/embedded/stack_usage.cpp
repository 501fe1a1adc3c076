// tests/embedded/stack_usage.cpp: worst-case stack depth of given root functions, from GCC's
// -fcallgraph-info=su call graphs (.ci files, VCG format; one per translation unit). A host tool
// of the bare-metal check (cmake/ci_arm.sh builds it with the host compiler), so that CI needs
// no Python.
//
// Every node carries its own frame ("N bytes (static)", or "dynamic"/"dynamic,bounded" when it
// uses alloca or a VLA); the depth of a root is its frame plus the deepest callee chain. Calls to
// functions outside the analysed units (libm's sinf, memset, ...) have no frame information: they
// are listed per root as "external" and not counted (newlib's float libm routines use tens to a
// few hundred bytes). Recursion is reported (the depth is then unbounded) and makes the run fail,
// as does a dynamic frame.
//
// usage: stack_usage [--root REGEX]... [--forbid REGEX]... [--limit BYTES] FILE.ci...
// prints one line per root: "<bytes> <demangled name>" and its deepest path; exit 1 on
// recursion, a dynamic frame, no root matched, a forbidden external callee reached (--forbid),
// or a depth above --limit; exit 2 on a usage or read error.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Graph {
  std::map<std::string, long> frames;               // title -> own frame, bytes
  std::map<std::string, std::string> names;         // title -> demangled name (label line 1)
  std::map<std::string, std::string> kinds;         // title -> "static", "dynamic", ...
  std::map<std::string, std::vector<std::string>> edges;
};

// The quoted string that follows `key` at or after `pos` (VCG escapes \" and \\), or false.
bool quoted_after(const std::string& text, const std::string& key, std::size_t& pos,
                  std::string& out) {
  const std::size_t k = text.find(key, pos);
  if (k == std::string::npos) return false;
  std::size_t i = text.find('"', k + key.size());
  if (i == std::string::npos) return false;
  out.clear();
  for (++i; i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      out += text[i];
      ++i;
    }
    out += text[i];
  }
  pos = i + 1;
  return true;
}

// "...\n<N> bytes (<kind>)" at the end of a node label.
bool parse_frame(const std::string& label, long& bytes, std::string& kind) {
  static const std::regex frame(R"(\\n(\d+) bytes \(([a-z,]+)\))");
  std::smatch m;
  if (!std::regex_search(label, m, frame)) return false;
  bytes = std::strtol(m[1].str().c_str(), nullptr, 10);
  kind = m[2].str();
  return true;
}

bool parse_file(const std::string& path, Graph& g) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  for (;;) {
    const std::size_t node = text.find("node:", pos);
    const std::size_t edge = text.find("edge:", pos);
    if (node == std::string::npos && edge == std::string::npos) break;
    if (edge == std::string::npos || (node != std::string::npos && node < edge)) {
      pos = node + 5;
      std::string title, label;
      if (!quoted_after(text, "title:", pos, title) || !quoted_after(text, "label:", pos, label))
        break;
      g.names[title] = label.substr(0, label.find("\\n"));
      long bytes = 0;
      std::string kind;
      if (parse_frame(label, bytes, kind)) {
        g.frames[title] = bytes;
        g.kinds[title] = kind;
      }
    } else {
      pos = edge + 5;
      std::string src, dst;
      if (!quoted_after(text, "sourcename:", pos, src) ||
          !quoted_after(text, "targetname:", pos, dst))
        break;
      g.edges[src].push_back(dst);
    }
  }
  return true;
}

// Node titles are "unit.cpp:mangled" for local symbols and "mangled" for external ones.
std::string short_title(const std::string& title) {
  const std::size_t colon = title.find(':');
  if (colon != std::string::npos && title.rfind("_Z", 0) != 0) return title.substr(colon + 1);
  return title;
}

struct Result {
  long depth = 0;
  std::vector<std::string> path;
  std::set<std::string> external;
};

class Analysis {
 public:
  explicit Analysis(const Graph& g) : g_(g) {
    for (const auto& f : g_.frames) by_symbol_.emplace(short_title(f.first), f.first);
  }

  bool failed() const { return failed_; }

  // Titles of one function may differ between units (local "unit:sym" vs external "sym"):
  // resolve an external reference to a defined node of the same symbol when there is one.
  std::string resolve(const std::string& title) const {
    if (g_.frames.count(title)) return title;
    const auto s = by_symbol_.find(short_title(title));
    if (s != by_symbol_.end()) return s->second;
    // Complete-object constructors/destructors (C1, D1) are aliases of the base-object ones
    // (C2, D2; C4, D4 unified), which carry the frame.
    static const std::pair<const char*, const char*> aliases[] = {
        {"C1", "C2"}, {"D1", "D2"}, {"C1", "C4"}, {"D1", "D4"}};
    for (const auto& a : aliases) {
      const std::size_t i = title.rfind(a.first);
      if (i == std::string::npos) continue;
      std::string alias = title;
      alias.replace(i, 2, a.second);
      if (g_.frames.count(alias)) return alias;
    }
    return title;
  }

  std::string name(const std::string& title) const {
    const auto n = g_.names.find(title);
    return n == g_.names.end() ? title : n->second;
  }

  Result depth(const std::string& raw) {
    const std::string title = resolve(raw);
    const auto memo = memo_.find(title);
    if (memo != memo_.end()) return memo->second;
    if (stack_.count(title)) {
      std::printf("  recursion through %s\n", name(title).c_str());
      failed_ = true;
      return {};
    }
    const auto frame = g_.frames.find(title);
    if (frame == g_.frames.end()) {
      Result r;
      r.external.insert(name(title));
      return r;
    }
    const auto kind = g_.kinds.find(title);
    if (kind != g_.kinds.end() && kind->second != "static") {
      std::printf("  dynamic stack frame in %s (%s)\n", name(title).c_str(),
                  kind->second.c_str());
      failed_ = true;
    }
    stack_.insert(title);
    Result best;
    std::set<std::string> external;
    const auto callees = g_.edges.find(title);
    if (callees != g_.edges.end()) {
      for (const std::string& callee : callees->second) {
        Result r = depth(callee);
        external.insert(r.external.begin(), r.external.end());
        if (r.depth > best.depth) best = std::move(r);
      }
    }
    stack_.erase(title);
    Result result;
    result.depth = frame->second + best.depth;
    result.path.push_back(title);
    result.path.insert(result.path.end(), best.path.begin(), best.path.end());
    result.external = std::move(external);
    memo_[title] = result;
    return result;
  }

  long frame(const std::string& title) const { return g_.frames.at(title); }

 private:
  const Graph& g_;
  std::map<std::string, std::string> by_symbol_;
  std::map<std::string, Result> memo_;
  std::set<std::string> stack_;
  bool failed_ = false;
};

bool matches_any(const std::vector<std::regex>& res, const std::string& s) {
  return std::any_of(res.begin(), res.end(),
                     [&](const std::regex& r) { return std::regex_search(s, r); });
}

int usage() {
  std::fprintf(stderr,
               "usage: stack_usage [--root REGEX]... [--forbid REGEX]... [--limit BYTES] "
               "FILE.ci...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> root_text;
  std::vector<std::regex> roots, forbid;
  std::vector<std::string> files;
  long limit = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--root" || a == "--forbid" || a == "--limit") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--root") {
        root_text.push_back(v);
        roots.emplace_back(v);
      } else if (a == "--forbid") {
        forbid.emplace_back(v);
      } else {
        char* end = nullptr;
        limit = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end != '\0' || limit < 0) return usage();
      }
    } else if (a.rfind("--", 0) == 0) {
      return usage();
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) return usage();

  Graph g;
  for (const std::string& f : files) {
    if (!parse_file(f, g)) {
      std::fprintf(stderr, "stack_usage: cannot read %s\n", f.c_str());
      return 2;
    }
  }
  Analysis analysis(g);

  std::vector<std::string> root_titles;
  for (const auto& f : g.frames) {
    if (matches_any(roots, analysis.name(f.first))) root_titles.push_back(f.first);
  }
  if (root_titles.empty()) {
    std::string list;
    for (const std::string& r : root_text) list += " '" + r + "'";
    std::printf("stack_usage: no root function matched%s\n", list.c_str());
    return 1;
  }
  std::sort(root_titles.begin(), root_titles.end(), [&](const std::string& a, const std::string& b) {
    return analysis.name(a) < analysis.name(b);
  });

  long worst = 0;
  bool failed = false;
  for (const std::string& title : root_titles) {
    const Result r = analysis.depth(title);
    worst = std::max(worst, r.depth);
    const std::string n = analysis.name(title);
    std::printf("%6ld bytes  %s\n", r.depth, n.substr(0, n.find('(')).c_str());
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      std::printf("         + %5ld  %s\n", analysis.frame(r.path[i]),
                  analysis.name(r.path[i]).substr(0, 110).c_str());
    }
    if (!r.external.empty()) {
      std::string list;
      for (const std::string& e : r.external) list += (list.empty() ? "" : ", ") + e;
      std::printf("         external (not counted): %s\n", list.c_str());
    }
    std::string bad;
    for (const std::string& e : r.external) {
      if (matches_any(forbid, e)) bad += (bad.empty() ? "" : ", ") + e;
    }
    if (!bad.empty()) {
      std::printf("         FORBIDDEN callee(s) reached: %s\n", bad.c_str());
      failed = true;
    }
  }
  std::printf("stack_usage: worst %ld bytes over %zu root(s)\n", worst, root_titles.size());
  if (limit > 0 && worst > limit) {
    std::printf("stack_usage: above the limit of %ld bytes\n", limit);
    return 1;
  }
  return failed || analysis.failed() ? 1 : 0;
}
