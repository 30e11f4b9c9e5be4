#include "vtloc/ports/output_path.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace vtloc::ports {

namespace fs = std::filesystem;

namespace {

/// Whether `p` is `root` or below it, component by component (both normalised).
bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator of root
    if (q == p.end() || *r != *q) return false;
  }
  return true;
}

}  // namespace

fs::path resolve_output_path(const fs::path& root, const std::string& request, bool create_dirs,
                             const std::string& extension) {
  if (request.empty()) throw std::invalid_argument("empty file name");
  if (request.size() > 1024) throw std::invalid_argument("file name longer than 1024 characters");
  if (std::any_of(request.begin(), request.end(),
                  [](char c) { return std::iscntrl(static_cast<unsigned char>(c)) != 0; }))
    throw std::invalid_argument("control characters in the file name");
  std::string lower = request;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::size_t n = extension.size();
  if (lower.size() <= n || lower.compare(lower.size() - n, n, extension) != 0 ||
      lower.back() == '/' || fs::path(request).filename() == extension)
    throw std::invalid_argument("'" + request + "': only " + extension + " files can be written");
  const fs::path requested(request);
  for (const auto& part : requested)
    if (part == "..") throw std::invalid_argument("'" + request + "': '..' is not allowed");
  const fs::path target =
      (requested.is_absolute() ? requested : root / requested).lexically_normal();
  if (!inside(root, target) || target == root)
    throw std::invalid_argument("'" + request + "' is outside the output directory " +
                                root.string());
  // Symbolic links: the existing part of the parent must resolve inside root, before anything
  // is created, and again after.
  const fs::path parent = target.parent_path();
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(parent, ec);
  if (ec || !inside(root, resolved))
    throw std::invalid_argument("'" + request + "' leads outside the output directory " +
                                root.string() + " (symbolic link)");
  if (create_dirs) {
    fs::create_directories(parent, ec);
    if (ec) throw std::invalid_argument("cannot create " + parent.string() + ": " + ec.message());
    const fs::path again = fs::canonical(parent, ec);
    if (ec || !inside(root, again))
      throw std::invalid_argument("'" + request + "' leads outside the output directory " +
                                  root.string() + " (symbolic link)");
  }
  if (fs::is_directory(fs::symlink_status(target)))
    throw std::invalid_argument("'" + request + "' is a directory");
  return target;
}

fs::path read_output_dir(const SettingsReader& settings, const std::string& key,
                         const std::string& fallback) {
  const std::string dir = settings.finder().getString(key, fallback);
  if (dir.empty()) settings.fail(key, "must not be empty");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path canonical = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(canonical))
    settings.fail(key, "'" + dir + "' is not a usable directory" +
                           (ec ? ": " + ec.message() : std::string()));
  return canonical;
}

}  // namespace vtloc::ports
