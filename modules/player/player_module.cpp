#include "player_module.h"

#include <chrono>
#include <map>
#include <stdexcept>

#include "vtloc/dataset/dataset_folder.h"
#include "vtloc/dataset/image_files.h"
#include "vtloc/ports/name_client.h"

namespace vtloc::player {

const ports::LogComponent& player_log() {
  static const ports::LogComponent log("vtloc-player", ports::LogRate{2.0, 10.0});
  return log;
}

double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

PlayerModule::PlayerModule() { setName(settings_.name); }

PlayerModule::~PlayerModule() { close(); }

void PlayerModule::load(const std::filesystem::path& dir) {
  const std::vector<std::filesystem::path> folders = dataset::find_datasets(dir);
  if (folders.empty())
    throw std::runtime_error(dir.string() +
                             ": no dataset folder (a folder with info.log and data.log) in it");
  std::map<std::string, std::filesystem::path> by_port;
  for (const auto& folder : folders) {
    dataset::Dataset d = dataset::load_dataset(folder);  // throws with the file and line
    const std::string port = settings_.prefix + d.info.source;
    if (const auto [it, fresh] = by_port.emplace(port, folder); !fresh)
      throw std::runtime_error(folder.string() + " and " + it->second.string() +
                               " both replay on " + port);
    for (const dataset::SkippedLine& s : d.skipped)
      player_log().warn((folder / "data.log").string() + ":" + std::to_string(s.line) +
                        ": line skipped: " + s.reason);
    skipped_lines_ += d.skipped.size();
    truncated_ += d.truncated ? 1 : 0;
    datasets_.push_back(std::move(d));
  }
}

bool PlayerModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);  // throws with the file, line and key
  setName(settings_.name);
  load(settings_.dir);
  const ports::NameClient names;
  for (const dataset::Dataset& d : datasets_) {
    const std::string port = settings_.prefix + d.info.source;
    if (names.query(port))
      throw std::runtime_error(port +
                               " is registered already (is the recorded source running? "
                               "--prefix P replays beside it)");
    Output out;
    if (d.info.type == dataset::kBottleType) {
      out.bottle = std::make_unique<ports::BufferedPort<ports::Bottle>>();
      out.bottle->open(port);
    } else {
      out.image = std::make_unique<ports::BufferedPort<ports::Image>>();
      out.image->open(port);
    }
    outputs_.push_back(std::move(out));
  }
  playback_ = std::make_unique<dataset::Playback>(dataset::make_timeline(datasets_));
  playback_->set_speed(settings_.speed, steady_now());
  playback_->set_loop(settings_.loop);
  if (settings_.autoplay) playback_->play(steady_now());
  thread_ = std::thread([this] { run(); });
  ports::PortOptions rpc_opts;
  rpc_opts.max_message_bytes = 64 * 1024;
  attach(rpc_);
  rpc_.open(getName("rpc"), rpc_opts);  // last: once it exists, everything is ready
  player_log().info("ready: " + rpc_.name() + ", " + std::to_string(datasets_.size()) +
                    " datasets, " + std::to_string(playback_->size()) + " messages over " +
                    std::to_string(playback_->duration()) + " s from " + settings_.dir.string() +
                    (skipped_lines_ > 0 ? ", " + std::to_string(skipped_lines_) + " lines skipped"
                                        : std::string()) +
                    (settings_.autoplay ? ", playing" : ", stopped (rpc play)"));
  return true;
}

namespace {

// The recorded envelope (or none), then the write.
template <typename T>
void write_with_envelope(ports::BufferedPort<T>& out, const dataset::DataRecord& r, bool strict) {
  if (r.seq >= 0)
    out.setEnvelope(ports::Stamp{r.seq, r.stamps.front()});
  else
    out.clearEnvelope();  // recorded without one
  out.write(strict);
}

// The image file a record of an Image or Depth folder names ("00000012.ppm [rgb]"): a file of
// that folder only.
std::filesystem::path image_file(const dataset::Dataset& d, const dataset::DataRecord& r) {
  const std::string name = r.message.size() >= 1 ? r.message.get(0).asString() : "";
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument("line " + std::to_string(r.line) + " of " +
                                (d.folder / "data.log").string() +
                                " does not name an image file of its folder");
  return d.folder / name;
}

}  // namespace

void PlayerModule::send(const dataset::TimelineEntry& e) {
  const dataset::Dataset& d = datasets_[e.dataset];
  const dataset::DataRecord& r = d.records[e.record];
  Output& out = outputs_[e.dataset];
  if (out.bottle) {
    out.bottle->prepare() = r.message;
    write_with_envelope(*out.bottle, r, settings_.strict);
    return;
  }
  ports::Image image;
  try {
    image = dataset::read_image_file(image_file(d, r));
  } catch (const std::exception& e) {
    ++bad_images_;
    player_log().warn(std::string("image skipped: ") + e.what());
    return;
  }
  out.image->prepare() = std::move(image);
  write_with_envelope(*out.image, r, settings_.strict);
}

void PlayerModule::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!quit_) {
    const std::vector<std::size_t> due = playback_->take_due(steady_now());
    if (!due.empty()) {
      std::vector<dataset::TimelineEntry> entries;
      for (std::size_t i : due) entries.push_back(playback_->timeline()[i]);
      lock.unlock();
      for (const dataset::TimelineEntry& e : entries) send(e);
      lock.lock();
      sent_ += entries.size();
      continue;
    }
    if (const std::optional<double> next = playback_->next_due()) {
      const auto at = std::chrono::steady_clock::time_point(
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(*next)));
      wake_.wait_until(lock, at);
    } else {
      wake_.wait(lock);
    }
  }
}

void PlayerModule::control(const std::function<void(dataset::Playback&, double)>& change) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    change(*playback_, steady_now());
  }
  wake_.notify_all();
}

bool PlayerModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  return commands_.dispatch(command, reply);  // false for a stop word: basicRespond says [bye]
}

bool PlayerModule::interruptModule() {
  rpc_.interrupt();
  return true;
}

bool PlayerModule::close() {
  rpc_.close();
  if (thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  for (auto& out : outputs_) out.finish();
  outputs_.clear();
  return true;
}

}  // namespace vtloc::player
