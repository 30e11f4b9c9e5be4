#include "recorder_module.h"

#include <algorithm>
#include <stdexcept>

#include "vtloc/dataset/dataset_folder.h"

namespace vtloc::recorder {

const ports::LogComponent& recorder_log() {
  static const ports::LogComponent log("vtloc-recorder", ports::LogRate{1.0, 5.0});
  return log;
}

RecorderModule::RecorderModule() { setName(settings_.name); }

RecorderModule::~RecorderModule() { close(); }

double RecorderModule::getPeriod() {
  return std::min({settings_.connect_period, settings_.flush_period, 0.5});
}

bool RecorderModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);  // throws with the file, line and key
  setName(settings_.name);
  queue_ = std::make_unique<WriteQueue>(settings_.max_queue_mb << 20, [](const RecordedPort& port,
                                                                         const std::string& why) {
    recorder_log().warn(port.local() + ": message from " + port.source() + " not recorded: " + why);
  });
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sources_ = settings_.ports;
    if (settings_.autostart && !sources_.empty()) start_session(settings_.session);
  }
  ports::PortOptions rpc_opts;
  rpc_opts.max_message_bytes = 64 * 1024;
  attach(rpc_);
  rpc_.open(getName("rpc"), rpc_opts);  // last: once it exists, everything is ready
  recorder_log().info("ready: " + rpc_.name() + ", output " + settings_.output_dir.string() +
                      (recording_ ? ", recording " + std::to_string(sources_.size()) +
                                        " ports into " + session_folder_.string()
                                  : std::string(", not recording (rpc start)")));
  return true;
}

void RecorderModule::start_session(const std::string& session) {
  check_session_name(session);
  const std::filesystem::path folder = settings_.overwrite
                                           ? settings_.output_dir / session
                                           : dataset::unused_folder(settings_.output_dir, session);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error(folder.string() + ": cannot be created: " + ec.message());
  session_folder_ = std::filesystem::canonical(folder);
  if (session_folder_.parent_path() != settings_.output_dir)  // a symbolic link leading out
    throw std::runtime_error(folder.string() + " leads outside output_dir " +
                             settings_.output_dir.string());
  recording_ = true;
  ++sessions_;
  for (const SourceSpec& s : sources_) start_port(s);
  next_connect_ = {};  // connect at the next cycle
}

void RecorderModule::start_port(const SourceSpec& spec) {
  const std::filesystem::path folder = session_folder_ / dataset::port_folder(spec.port);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error(folder.string() + ": cannot be created: " + ec.message());
  const std::filesystem::path real = std::filesystem::canonical(folder);
  const auto rel = real.lexically_relative(session_folder_);
  if (rel.empty() || *rel.begin() == "..")
    throw std::runtime_error(folder.string() + " leads outside the session folder");
  ports::PortOptions opts;
  opts.max_message_bytes = settings_.max_message_bytes;
  opts.allow_outputs = false;
  auto port = std::make_shared<RecordedPort>(
      spec.port, spec.kind, getName() + spec.port + ":i", real, settings_.stamps, opts,
      [this](RecordedPort& p, Arrival&& a) {
        std::shared_ptr<RecordedPort> self;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          const auto it = ports_.find(p.source());
          if (it == ports_.end() || it->second.get() != &p) return;  // being removed
          self = it->second;
        }
        if (!queue_->push(std::move(self), std::move(a)))
          recorder_log().warn(p.local() + ": message from " + p.source() +
                              " dropped: the write queue is full (max_queue_mb " +
                              std::to_string(settings_.max_queue_mb) + ")");
      });
  ports_[spec.port] = std::move(port);
}

void RecorderModule::finish_port(const std::shared_ptr<RecordedPort>& port) {
  port->close(ports::NameClient());
  queue_->drain();
  try {
    port->flush();
  } catch (const std::exception& e) {
    recorder_log().warn(e.what());
  }
}

std::uint64_t RecorderModule::stop_session() {
  std::vector<std::shared_ptr<RecordedPort>> ports;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [source, port] : ports_) ports.push_back(port);
    recording_ = false;
  }
  std::uint64_t records = 0;
  for (const auto& port : ports) {
    finish_port(port);  // still in ports_ while it closes: its last arrivals are queued
    records += port->records();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ports_.clear();
  return records;
}

bool RecorderModule::updateModule() {
  const auto now = std::chrono::steady_clock::now();
  std::vector<std::shared_ptr<RecordedPort>> ports;
  bool connect = false, flush = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [source, port] : ports_) ports.push_back(port);
    if (now >= next_connect_) {
      connect = true;
      next_connect_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(settings_.connect_period));
    }
    if (now >= next_flush_) {
      flush = true;
      next_flush_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(settings_.flush_period));
    }
  }
  const ports::NameClient names;
  for (const auto& port : ports) {
    if (connect) {
      const bool was = port->connected();
      const bool is = port->maintain(names);
      if (was != is)
        recorder_log().info(port->source() + (is ? " connected to " : " lost by ") + port->local());
    }
    if (flush) {
      try {
        port->flush();
      } catch (const std::exception& e) {
        recorder_log().warn(e.what());
      }
    }
  }
  return true;
}

bool RecorderModule::respond(const ports::Bottle& command, ports::Bottle& reply) {
  return commands_.dispatch(command, reply);  // false for a stop word: basicRespond says [bye]
}

bool RecorderModule::interruptModule() {
  rpc_.interrupt();
  return true;
}

bool RecorderModule::close() {
  rpc_.close();
  if (queue_) {
    std::lock_guard<std::mutex> control(control_mutex_);
    bool was_recording = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      was_recording = recording_;
    }
    const std::uint64_t records = stop_session();
    if (was_recording)
      recorder_log().info("stopped: " + std::to_string(records) + " records of this session");
    queue_.reset();
  }
  return true;
}

}  // namespace vtloc::recorder
