// PLY point clouds and CSV contacts.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "vtloc/geometry/point_cloud.h"

namespace vtloc::geometry {
namespace {

static_assert(std::endian::native == std::endian::little, "binary PLY I/O assumes little endian");

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error("point cloud '" + path + "': " + problem);
}

struct Property {
  std::string name;
  std::string type;       // scalar type, or the count type for lists
  std::string item_type;  // list item type ("" for scalars)
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

int type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
      t == "float32") {
    return 4;
  }
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// Reads one binary little-endian value of PLY type `t` as double.
double read_binary(std::istream& in, const std::string& t) {
  unsigned char b[8] = {};
  in.read(reinterpret_cast<char*>(b), type_size(t));
  auto as = [&b]<typename T>(T) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return static_cast<double>(v);
  };
  if (t == "char" || t == "int8") return as(std::int8_t{});
  if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
  if (t == "short" || t == "int16") return as(std::int16_t{});
  if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
  if (t == "int" || t == "int32") return as(std::int32_t{});
  if (t == "uint" || t == "uint32") return as(std::uint32_t{});
  if (t == "float" || t == "float32") return as(float{});
  return as(double{});
}

}  // namespace

PointCloud read_ply_cloud(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") fail(path, "not a PLY file");
  std::string format;
  std::vector<Element> elements;
  bool ended = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ss(line);
    std::string kw;
    ss >> kw;
    if (kw == "format") {
      ss >> format;
    } else if (kw == "element") {
      Element e;
      long long count = -1;
      ss >> e.name >> count;
      if (e.name.empty() || count < 0) fail(path, "bad element line '" + line + "'");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) fail(path, "property before any element");
      Property p;
      ss >> p.type;
      if (p.type == "list") ss >> p.type >> p.item_type;
      ss >> p.name;
      const bool ok = type_size(p.type) > 0 && (p.item_type.empty() || type_size(p.item_type) > 0);
      if (p.name.empty() || !ok) fail(path, "bad property line '" + line + "'");
      elements.back().properties.push_back(p);
    } else if (kw == "end_header") {
      ended = true;
      break;
    } else if (kw != "comment" && kw != "obj_info" && !kw.empty()) {
      fail(path, "unknown header line '" + line + "'");
    }
  }
  if (!ended) fail(path, "header has no end_header");
  const bool ascii = format == "ascii";
  if (!ascii && format != "binary_little_endian") {
    fail(path, "unsupported format '" + format + "' (ascii or binary_little_endian)");
  }

  PointCloud cloud;
  bool found_vertex = false;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    int ix = -1, iy = -1, iz = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      const bool real = p.item_type.empty() && (p.type == "float" || p.type == "double" ||
                                                p.type == "float32" || p.type == "float64");
      if (p.name == "x" && real) ix = static_cast<int>(k);
      if (p.name == "y" && real) iy = static_cast<int>(k);
      if (p.name == "z" && real) iz = static_cast<int>(k);
    }
    if (is_vertex) {
      found_vertex = true;
      if (ix < 0 || iy < 0 || iz < 0) fail(path, "vertex element lacks float/double x, y, z");
      cloud.points.reserve(std::min<std::size_t>(e.count, 1u << 20));  // count is untrusted
    }
    std::vector<double> values(e.properties.size());
    for (std::size_t i = 0; i < e.count; ++i) {
      if (ascii) {
        if (!std::getline(in, line))
          fail(path, "truncated " + e.name + " data at item " + std::to_string(i));
        std::istringstream ss(line);
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          std::string tok;
          if (!(ss >> tok)) fail(path, e.name + " " + std::to_string(i) + ": missing values");
          char* end = nullptr;
          values[k] = std::strtod(tok.c_str(), &end);
          if (*end != '\0')
            fail(path, e.name + " " + std::to_string(i) + ": '" + tok + "' is not a number");
          if (!p.item_type.empty()) {
            for (long long j = 0; j < static_cast<long long>(values[k]); ++j) ss >> tok;
          }
        }
      } else {
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          values[k] = read_binary(in, p.type);
          if (!p.item_type.empty()) {
            const auto n = static_cast<std::streamoff>(values[k]);
            in.seekg(n * type_size(p.item_type), std::ios::cur);
          }
        }
        if (!in) fail(path, "truncated " + e.name + " data at item " + std::to_string(i));
      }
      if (is_vertex) cloud.points.emplace_back(values[ix], values[iy], values[iz]);
    }
  }
  if (!found_vertex) fail(path, "no vertex element");
  return cloud;
}

void write_ply_cloud(const PointCloud& cloud, const std::string& path, PlyFormat format) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot open for writing");
  const bool ascii = format == PlyFormat::ascii;
  out << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
      << "comment written by vtloc\nelement vertex " << cloud.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
  if (ascii) {
    out << std::setprecision(17);
    for (const auto& p : cloud.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  } else {
    for (const auto& p : cloud.points) {
      const double v[3] = {p.x(), p.y(), p.z()};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
  out.flush();
  if (!out) fail(path, "write failed");
}

PointCloud read_contacts_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("contacts '" + path + "': cannot open");
  PointCloud cloud;
  std::string line;
  bool first = true;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::istringstream ss(line);
    double v[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      std::string tok;
      if (!std::getline(ss, tok, ',')) {
        ok = false;
        break;
      }
      const char* s = tok.c_str();
      char* end = nullptr;
      v[k] = std::strtod(s, &end);
      while (*end == ' ' || *end == '\t') ++end;
      ok = end != s && *end == '\0' && std::isfinite(v[k]);
    }
    std::string rest;
    if (ok && std::getline(ss, rest, ',') && rest.find_first_not_of(" \t") != std::string::npos) {
      throw std::runtime_error("contacts '" + path + "' line " + std::to_string(n) +
                               ": expected 3 values x,y,z");
    }
    if (!ok) {
      // A header is a first line whose first field is not a number (e.g. "x,y,z").
      const std::string head = line.substr(start, line.find(',', start) - start);
      char* end = nullptr;
      std::strtod(head.c_str(), &end);
      if (first && end == head.c_str()) {
        first = false;
        continue;
      }
      throw std::runtime_error("contacts '" + path + "' line " + std::to_string(n) +
                               ": expected three finite numbers x,y,z, got '" + line + "'");
    }
    first = false;
    cloud.points.emplace_back(v[0], v[1], v[2]);
  }
  return cloud;
}

void write_contacts_csv(const PointCloud& cloud, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("contacts '" + path + "': cannot open for writing");
  out << "x,y,z\n" << std::setprecision(17);
  for (const auto& p : cloud.points) out << p.x() << ',' << p.y() << ',' << p.z() << '\n';
  if (!out) throw std::runtime_error("contacts '" + path + "': write failed");
}

PointCloud transformed(const PointCloud& cloud, const Pose& pose) {
  PointCloud out;
  out.points.reserve(cloud.points.size());
  for (const auto& p : cloud.points) out.points.push_back(pose.transform(p));
  return out;
}

}  // namespace vtloc::geometry
