// The grid cache: hashing, the file format, atomic replacement (see grid_cache.h).
#include "vtloc/geometry/grid_cache.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

namespace vtloc::geometry {
namespace {

constexpr char kMagic[8] = {'V', 'T', 'L', 'O', 'C', 'G', 'R', 'D'};
// Bump whenever a node value of the same mesh and options would change (the build's algorithm).
constexpr std::uint32_t kFormatVersion = 1;

// A 64-bit hash of a byte sequence, two lanes with different seeds for a 128-bit key. Not
// cryptographic: it tells files apart and catches corruption, nothing adversarial.
class Hash {
 public:
  explicit Hash(std::uint64_t seed) : h_(seed ^ 0x9E3779B97F4A7C15ull) {}
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      word(w);
    }
    std::uint64_t tail = 0;
    if (n > i) std::memcpy(&tail, p + i, n - i);
    word(tail ^ (static_cast<std::uint64_t>(n - i) << 56));
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  std::uint64_t digest() const {
    std::uint64_t x = h_;
    x ^= x >> 33;
    x *= 0xFF51AFD7ED558CCDull;
    x ^= x >> 33;
    x *= 0xC4CEB9FE1A85EC53ull;
    return x ^ (x >> 33);
  }

 private:
  void word(std::uint64_t w) {
    h_ ^= w * 0x87C37B91114253D5ull;
    h_ = std::rotl(h_, 31) * 0x4CF5AD432745937Full + 0x52DCE729ull;
  }
  std::uint64_t h_;
};

// Everything a file is checked against, in the order it is written.
struct Header {
  std::uint32_t version = kFormatVersion;
  std::uint64_t key[2] = {0, 0};
  std::uint64_t vertices = 0, faces = 0;
  double cell_size = 0.0, margin = 0.0, band = 0.0;
  std::int32_t resolution = 0, coarse_factor = 0, signed_distance = 0;
  std::int32_t nx = 0, ny = 0, nz = 0;
  std::uint64_t floats = 0;

  template <class F>
  void fields(F&& f) {
    f(version), f(key[0]), f(key[1]), f(vertices), f(faces), f(cell_size), f(margin), f(band);
    f(resolution), f(coarse_factor), f(signed_distance), f(nx), f(ny), f(nz), f(floats);
  }
  bool operator==(const Header& o) const {
    return version == o.version && key[0] == o.key[0] && key[1] == o.key[1] &&
           vertices == o.vertices && faces == o.faces && cell_size == o.cell_size &&
           margin == o.margin && band == o.band && resolution == o.resolution &&
           coarse_factor == o.coarse_factor && signed_distance == o.signed_distance && nx == o.nx &&
           ny == o.ny && nz == o.nz && floats == o.floats;
  }
};

// The header a grid of `exact` with `options` must have (lattice from the built grid, or a
// 0 count when only the key is wanted).
Header expected_header(const ExactBackend& exact, const GridOptions& o) {
  Header h;
  const TriangleMesh& mesh = exact.mesh();
  h.vertices = mesh.vertices.size();
  h.faces = mesh.faces.size();
  h.cell_size = o.cell_size;
  h.margin = o.margin;
  h.band = o.band;
  h.resolution = o.resolution;
  h.coarse_factor = o.band > 0.0 ? o.coarse_factor : 0;
  h.signed_distance = o.signed_distance ? 1 : 0;
  std::array<Hash, 2> lanes = {Hash(1), Hash(2)};
  for (Hash& k : lanes) {
    k.value(kFormatVersion);
    k.value(h.vertices);
    k.value(h.faces);
    k.bytes(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vector3));
    k.bytes(mesh.faces.data(), mesh.faces.size() * sizeof(mesh.faces[0]));
    k.value(h.cell_size);
    k.value(h.margin);
    k.value(h.band);
    k.value(h.resolution);
    k.value(h.coarse_factor);
    k.value(h.signed_distance);
  }
  h.key[0] = lanes[0].digest();
  h.key[1] = lanes[1].digest();
  return h;
}

std::string key_text(const Header& h) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.key[0]),
                static_cast<unsigned long long>(h.key[1]));
  return buf;
}

std::uint64_t checksum(std::span<const float> values) {
  Hash h(3);
  h.bytes(values.data(), values.size_bytes());
  return h.digest();
}

// Reads the cached grid; throws std::runtime_error naming what does not match.
std::shared_ptr<const GridBackend> read_grid(const std::filesystem::path& file,
                                             std::shared_ptr<const ExactBackend> exact,
                                             const GridOptions& options, const Header& want) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot be opened");
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("not a vtloc grid file");
  Header got;
  got.fields([&](auto& v) { in.read(reinterpret_cast<char*>(&v), sizeof v); });
  if (!in) throw std::runtime_error("truncated header");
  if (got.version != kFormatVersion)
    throw std::runtime_error("format version " + std::to_string(got.version) + ", expected " +
                             std::to_string(kFormatVersion));
  Header expected = want;
  expected.nx = got.nx, expected.ny = got.ny, expected.nz = got.nz, expected.floats = got.floats;
  if (!(got == expected)) throw std::runtime_error("built from another mesh or other options");
  const std::uint64_t nodes = static_cast<std::uint64_t>(got.nx) * got.ny * got.nz;
  if (got.nx < 2 || got.ny < 2 || got.nz < 2 || got.floats != 4 * nodes || nodes > 4e8)
    throw std::runtime_error("inconsistent node counts");
  auto grid =
      std::make_shared<const GridBackend>(std::move(exact), options, [&](std::span<float> values) {
        if (values.size() != got.floats)
          throw std::runtime_error("its lattice differs from the options'");
        if (!in.read(reinterpret_cast<char*>(values.data()),
                     static_cast<std::streamsize>(values.size_bytes())))
          throw std::runtime_error("truncated nodes");
        std::uint64_t sum = 0;
        if (!in.read(reinterpret_cast<char*>(&sum), sizeof sum))
          throw std::runtime_error("truncated");
        if (sum != checksum(values)) throw std::runtime_error("checksum mismatch (corrupt)");
        if (in.peek() != std::char_traits<char>::eof())
          throw std::runtime_error("trailing bytes after the nodes");
      });
  return grid;
}

// Writes atomically (temporary file, then rename); returns a warning, empty on success.
std::string write_grid(const std::filesystem::path& dir, const std::filesystem::path& file,
                       const GridBackend& grid, Header header) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      file.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::span<const float> values = grid.node_values();
  const Eigen::Vector3i n = grid.node_counts();
  header.nx = n.x(), header.ny = n.y(), header.nz = n.z();
  header.floats = values.size();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write " + tmp.string();
    out.write(kMagic, sizeof kMagic);
    header.fields([&](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); });
    out.write(reinterpret_cast<const char*>(values.data()),
              static_cast<std::streamsize>(values.size_bytes()));
    const std::uint64_t sum = checksum(values);
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      return "cannot write " + tmp.string() + " (disk full?)";
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return "cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message();
  }
  return {};
}

}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("VTLOC_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "vtloc";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "vtloc";
  return {};
}

const char* to_string(GridCacheOutcome::Status status) {
  switch (status) {
    case GridCacheOutcome::Status::off:
      return "off";
    case GridCacheOutcome::Status::hit:
      return "hit";
    case GridCacheOutcome::Status::stored:
      return "stored";
    case GridCacheOutcome::Status::rebuilt:
      return "rebuilt";
    case GridCacheOutcome::Status::unstored:
      return "unstored";
  }
  return "?";
}

std::shared_ptr<const GridBackend> load_or_build_grid(std::shared_ptr<const ExactBackend> exact,
                                                      const GridOptions& options,
                                                      const std::filesystem::path& cache_dir,
                                                      GridCacheOutcome& outcome) {
  outcome = {};
  if (!exact) throw std::invalid_argument("grid cache needs an exact backend");
  // The file is raw little-endian floats and integers.
  if (cache_dir.empty() || std::endian::native != std::endian::little)
    return std::make_shared<const GridBackend>(exact, options);
  const Header header = expected_header(*exact, options);
  outcome.file = cache_dir / ("grid-" + key_text(header) + ".bin");
  std::error_code ec;
  const bool present = std::filesystem::exists(outcome.file, ec);
  if (present) {
    try {
      auto grid = read_grid(outcome.file, exact, options, header);
      outcome.status = GridCacheOutcome::Status::hit;
      return grid;
    } catch (const std::exception& e) {
      outcome.warning =
          "grid cache file " + outcome.file.string() + " is unusable (" + e.what() + "): rebuilt";
    }
  }
  auto grid = std::make_shared<const GridBackend>(exact, options);
  const std::string failed = write_grid(cache_dir, outcome.file, *grid, header);
  if (failed.empty()) {
    outcome.status = present ? GridCacheOutcome::Status::rebuilt : GridCacheOutcome::Status::stored;
  } else {
    outcome.status = GridCacheOutcome::Status::unstored;
    outcome.warning += (outcome.warning.empty() ? "" : "; ") + std::string("grid cache: ") + failed;
  }
  return grid;
}

}  // namespace vtloc::geometry
