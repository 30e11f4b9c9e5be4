// Strict line-based OFF parser with line numbers in every error.
#include "off_format.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vtloc::geometry::detail {
namespace {

struct Line {
  std::size_t number;
  std::vector<std::string> tokens;
};

std::vector<Line> significant_lines(std::istream& in) {
  std::vector<Line> lines;
  std::string text;
  for (std::size_t n = 1; std::getline(in, text); ++n) {
    if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    std::istringstream ss(text);
    Line line{n, {}};
    for (std::string tok; ss >> tok;) line.tokens.push_back(tok);
    if (!line.tokens.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

TriangleMesh read_off(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("mesh '" + path + "': cannot open");
  const std::vector<Line> lines = significant_lines(in);
  auto fail = [&path](std::size_t line, const std::string& problem) {
    throw std::runtime_error("mesh '" + path + "' line " + std::to_string(line) + ": " + problem);
  };
  if (lines.empty()) throw std::runtime_error("mesh '" + path + "': file is empty");

  auto to_double = [&](const Line& l, std::size_t i) {
    const char* s = l.tokens[i].c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0') fail(l.number, "'" + l.tokens[i] + "' is not a number");
    return v;
  };
  auto to_count = [&](const Line& l, std::size_t i) {
    const char* s = l.tokens[i].c_str();
    char* end = nullptr;
    const long long v = std::strtoll(s, &end, 10);
    if (end == s || *end != '\0' || v < 0) {
      fail(l.number, "'" + l.tokens[i] + "' is not a non-negative integer");
    }
    return static_cast<std::size_t>(v);
  };

  // Header keyword, then "nv nf ne" on the same or the next line.
  const std::string& magic = lines[0].tokens[0];
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0) {
    fail(lines[0].number, "missing OFF header (found '" + magic + "')");
  }
  std::vector<std::pair<const Line*, std::size_t>> counts;  // (line, token index)
  std::size_t next = 0;
  for (std::size_t t = 1; t < lines[0].tokens.size(); ++t) counts.emplace_back(&lines[0], t);
  next = 1;
  if (counts.empty()) {
    if (lines.size() < 2) fail(lines[0].number, "missing vertex/face counts");
    for (std::size_t t = 0; t < lines[1].tokens.size(); ++t) counts.emplace_back(&lines[1], t);
    next = 2;
  }
  if (counts.size() < 2) fail(counts.empty() ? 1 : counts[0].first->number, "missing face count");
  const std::size_t nv = to_count(*counts[0].first, counts[0].second);
  const std::size_t nf = to_count(*counts[1].first, counts[1].second);
  if (lines.size() < next + nv + nf) {
    fail(lines.back().number, "file ends early: header announces " + std::to_string(nv) +
                                  " vertices and " + std::to_string(nf) + " faces");
  }

  TriangleMesh mesh;
  mesh.vertices.reserve(nv);
  mesh.faces.reserve(nf);
  for (std::size_t i = 0; i < nv; ++i) {
    const Line& l = lines[next + i];
    if (l.tokens.size() < 3) fail(l.number, "vertex needs 3 coordinates");
    mesh.vertices.emplace_back(to_double(l, 0), to_double(l, 1), to_double(l, 2));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const Line& l = lines[next + nv + f];
    const std::size_t k = to_count(l, 0);
    if (k < 3) fail(l.number, "face has " + std::to_string(k) + " vertices (need >= 3)");
    if (l.tokens.size() < k + 1)
      fail(l.number, "face lists fewer than " + std::to_string(k) + " indices");
    std::vector<std::uint32_t> idx(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t v = to_count(l, j + 1);
      if (v >= nv) {
        fail(l.number, "face uses vertex " + std::to_string(v) + " but there are only " +
                           std::to_string(nv) + " vertices");
      }
      idx[j] = static_cast<std::uint32_t>(v);
    }
    for (std::size_t j = 1; j + 1 < k; ++j) mesh.faces.push_back({idx[0], idx[j], idx[j + 1]});
  }
  return mesh;
}

}  // namespace vtloc::geometry::detail
