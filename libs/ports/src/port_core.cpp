// PortCore lifecycle, outputs and writing. Serving inputs: port_input.cpp; admin: port_admin.cpp.
#include "vtloc/ports/port_core.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <system_error>

#include "input_unit.h"
#include "output_unit.h"
#include "registration_keeper.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/host_address.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/log_rate_limiter.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

namespace {
std::string safe_name(const std::string& name) {
  std::string s;
  for (char c : name) s.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return s;
}
std::string env(const std::string& key) {
  const char* v = std::getenv(key.c_str());
  return v ? std::string(v) : std::string();
}
}  // namespace

std::string default_bind_address(const std::optional<NameServerAddress>& name_server) {
  std::optional<std::string> towards;
  if (name_server) towards = source_address_towards(name_server->host, name_server->port);
  return choose_bind_address(env("YARP_IP"), towards, local_interfaces());
}

PortCore::PortCore() = default;
PortCore::~PortCore() { close(); }

void PortCore::setHandler(MessageHandler h) { handler_ = std::move(h); }
void PortCore::setRawCarrierHandler(RawCarrierHandler h) { raw_handler_ = std::move(h); }

void PortCore::open(const std::string& requested, const PortOptions& opts) {
  if (open_) throw std::logic_error("port " + name_ + " is already open");
  opts_ = opts;
  // Open-time environment, as Port::open: YARP_PORTNUMBER and YARP_RENAME are both looked up
  // under the requested name (real YARP 3.12.3: YARP_PORT_PREFIX=/pre YARP_PORTNUMBER_r=10123
  // `yarp read /r` listens on 10123 as /pre/r; YARP_PORTNUMBER_pre_r is ignored), then the
  // prefix goes in front of the (renamed) name.
  if (std::string p = env("YARP_PORTNUMBER" + safe_name(requested));
      !p.empty() && opts_.port_number == 0)
    opts_.port_number = std::atoi(p.c_str());
  std::string name = requested;
  if (std::string r = env("YARP_RENAME" + safe_name(name)); !r.empty()) name = r;
  name = env("YARP_PORT_PREFIX") + name;
  if (!is_valid_port_name(name))
    throw std::runtime_error("invalid port name '" + name +
                             "' (must start with '/', not end with '/', have no spaces)");
  name_ = name;
  if (opts_.bind_address.empty()) {
    std::optional<NameServerAddress> server;
    if (opts_.register_name) {
      try {
        server = opts_.name_server ? *opts_.name_server : find_name_server();
      } catch (const std::exception&) {
        // No configuration: loopback here, and the registration below says what is missing.
      }
    }
    try {
      opts_.bind_address = default_bind_address(server);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot open " + name_ + ": " + e.what());
    }
  }
  listener_ = std::make_unique<TcpListener>(opts_.bind_address, opts_.port_number);
  std::string host = opts_.advertise_host;
  if (host.empty()) host = advertised_host(listener_->address(), local_interfaces());
  contact_ = Contact{name_, host, listener_->port(), "tcp"};
  if (opts_.register_name) {
    try {
      NameClient nc = opts_.name_server ? NameClient(*opts_.name_server) : NameClient();
      nc.registerName(contact_);
      registered_ = true;
    } catch (const std::exception& e) {
      listener_.reset();
      throw std::runtime_error("cannot open " + name_ + ": " + e.what());
    }
  }
  open_ = true;
  accept_thread_ = std::thread([this] { acceptLoop(); });
  if (registered_) {
    announce();
    kept_ = RegistrationKeeper::instance().keep([this] { checkRegistration(); });
  }
}

void PortCore::checkRegistration() {
  try {
    NameClient nc = opts_.name_server ? NameClient(*opts_.name_server) : NameClient();
    nc.setTimeout(std::chrono::milliseconds(2000));
    const std::optional<Contact> now = nc.query(name_);
    if (server_unreachable_) log_warn(name_ + ": the name server is reachable again");
    server_unreachable_ = false;
    if (now && now->host == contact_.host && now->port == contact_.port) {
      name_taken_logged_ = false;
      return;
    }
    if (now) {
      // Another port holds the name now: not fought over, but said once.
      if (!name_taken_logged_)
        log_warn(name_ + ": the name server gives this name to " + now->host + ":" +
                 std::to_string(now->port) + " now; this port stays reachable at " + contact_.host +
                 ":" + std::to_string(contact_.port) + " only");
      name_taken_logged_ = true;
      return;
    }
    nc.registerName(contact_);
    log_warn(name_ + ": registered again at " + contact_.host + ":" +
             std::to_string(contact_.port) + " (the name server had lost the name)");
    announce();
  } catch (const std::exception& e) {
    if (!server_unreachable_)
      log_warn(name_ + ": name server unreachable (" + e.what() +
               "); will register again when it is back");
    server_unreachable_ = true;
  }
}

void PortCore::announce() {
  // As Port::open: the properties yarpmanager and yarpviz read, then announce (the name server
  // restores persistent connections to an announced port). Failures cost nothing but those.
  try {
    NameClient nc = opts_.name_server ? NameClient(*opts_.name_server) : NameClient();
    const std::vector<std::string> carriers{"tcp", "fast_tcp", "text", "text_ack"};
    nc.set_property(name_, "offers", carriers);
    nc.set_property(name_, "accepts", carriers);
    nc.set_property(name_, "ips", {contact_.host});
    nc.set_property(name_, "process", {std::to_string(::getpid())});
    nc.announce(name_);
  } catch (const std::exception& e) {
    log_warn(name_ + ": could not announce to the name server: " + e.what());
  }
}

void PortCore::close() {
  if (!open_.exchange(false)) return;
  RegistrationKeeper::instance().release(kept_);
  if (registered_) {
    try {
      NameClient nc = opts_.name_server ? NameClient(*opts_.name_server) : NameClient();
      nc.unregisterName(name_);
    } catch (const std::exception& e) {
      log_warn(name_ + ": could not unregister: " + e.what());
    }
    registered_ = false;
  }
  listener_->close();
  if (accept_thread_.joinable()) accept_thread_.join();
  std::vector<std::shared_ptr<OutputUnit>> outs;
  {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    outs.swap(outputs_);
  }
  for (auto& u : outs) u->stop();
  waitForRepliesInFlight(std::chrono::seconds(2));
  {
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    for (auto& in : inputs_)
      if (in->stream) in->stream->request_close();
  }
  reapInputs(true);
  listener_.reset();
}

void PortCore::waitForRepliesInFlight(std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  const auto self = std::this_thread::get_id();
  for (;;) {
    bool busy = false;
    {
      std::lock_guard<std::mutex> lk(inputs_mutex_);
      for (const auto& in : inputs_) busy = busy || (in->busy && in->thread_id != self);
    }
    if (!busy || std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

Contact PortCore::contact() const { return contact_; }

namespace {
std::atomic<std::uint64_t> g_oversize_dropped{0};
}  // namespace

std::uint64_t oversize_messages_dropped() { return g_oversize_dropped.load(); }

void PortCore::replaceInputsFrom(const InputUnit& fresh) {
  if (fresh.sender.empty() || fresh.sender[0] != '/') return;
  std::lock_guard<std::mutex> lk(inputs_mutex_);
  for (const auto& in : inputs_) {
    if (in.get() == &fresh || !in->ready || in->sender != fresh.sender || !in->stream) continue;
    log_debug(name_ + ": a new connection from " + fresh.sender + " replaces the older one");
    in->stream->request_close();
  }
}
void count_oversize_message() { ++g_oversize_dropped; }

namespace {
std::atomic<std::size_t> g_max_total_inputs{4096};
std::atomic<std::size_t> g_total_inputs{0};  // connections being served, all ports
}  // namespace

void set_max_total_inputs(std::size_t n) { g_max_total_inputs = n; }
std::size_t max_total_inputs() { return g_max_total_inputs.load(); }

bool PortCore::admitInput() {
  if (inputs_.size() < opts_.max_inputs && g_total_inputs.load() < g_max_total_inputs.load())
    return true;
  ++refused_inputs_;
  static LogRateLimiter limiter(1.0, 5.0);
  static std::mutex limiter_mutex;
  std::lock_guard<std::mutex> lk(limiter_mutex);
  if (limiter.allow(LogRateLimiter::Clock::now())) {
    const std::uint64_t more = limiter.take_suppressed();
    log_warn(name_ + ": connection refused: " +
             (inputs_.size() >= opts_.max_inputs
                  ? "max_inputs (" + std::to_string(opts_.max_inputs) + ") reached"
                  : "the process's " + std::to_string(g_max_total_inputs.load()) +
                        " connections reached") +
             (more ? " (" + std::to_string(more) + " similar lines suppressed)" : ""));
  }
  return false;
}

void PortCore::acceptLoop() {
  main_tid_ = static_cast<long>(::gettid());
  for (;;) {
    std::unique_ptr<TcpStream> s = listener_->accept();
    if (!s) return;
    reapInputs(false);
    auto unit = std::make_shared<InputUnit>();
    unit->stream = std::move(s);
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    if (!open_) {
      unit->stream->close();
      return;
    }
    if (!admitInput()) {
      unit->stream->close();
      continue;
    }
    try {
      unit->thread = std::thread([this, unit] { serve(unit); });
    } catch (const std::system_error& e) {  // out of threads: refuse this one, keep serving
      ++refused_inputs_;
      log_warn(name_ + ": connection refused: cannot start its thread: " + e.what());
      unit->stream->close();
      continue;
    }
    ++g_total_inputs;
    inputs_.push_back(unit);
    unit->thread_id = unit->thread.get_id();
  }
}

void PortCore::inputEnded() { --g_total_inputs; }

void PortCore::reapInputs(bool all, bool exited_only) {
  std::list<std::shared_ptr<InputUnit>> finished;
  const auto self = std::this_thread::get_id();
  {
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    for (auto it = inputs_.begin(); it != inputs_.end();) {
      const bool ended = exited_only ? (*it)->exited.load() : (*it)->done.load();
      if ((*it)->thread_id != self && (all || ended)) {
        finished.push_back(*it);
        it = inputs_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& u : finished)
    if (u->thread.joinable()) u->thread.join();
}

bool PortCore::addOutput(const std::string& target, std::optional<Carrier> carrier,
                         std::string* why) {
  if (!opts_.allow_outputs) {
    if (why) *why = "Outputs not allowed";
    return false;
  }
  std::string name = target;
  // A contact string "carrier:/name" (e.g. "tcp://r") names its carrier.
  if (auto pos = target.find(":/"); pos != std::string::npos && target[0] != '/') {
    auto c = carrier_from_name(target.substr(0, pos));
    if (!c) {
      if (why) *why = "Do not know how to connect to " + target;
      return false;
    }
    carrier = c;
    name = target.substr(pos + 2);  // "tcp:/" + "/r"
  }
  std::optional<Contact> c;
  try {
    NameClient nc = opts_.name_server ? NameClient(*opts_.name_server) : NameClient();
    c = nc.query(name);
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
  if (!c) {
    if (why) *why = "Do not know how to connect to " + target;
    return false;
  }
  if (!carrier) carrier = carrier_from_name(c->carrier).value_or(Carrier::tcp);
  return addOutput(*c, *carrier, why);
}

bool PortCore::addOutput(const Contact& target, Carrier carrier, std::string* why) {
  if (!open_) {
    if (why) *why = "port is not open";
    return false;
  }
  if (!opts_.allow_outputs) {
    if (why) *why = "Outputs not allowed";
    return false;
  }
  removeOutput(target.name);  // a new connection to the same target replaces the old one
  if (outputCount() >= opts_.max_outputs) {
    if (why) *why = "RPC output already connected";
    return false;
  }
  auto unit = std::make_shared<OutputUnit>(target.name, target, carrier, opts_);
  try {
    unit->open(name_);
  } catch (const std::exception& e) {
    if (why) *why = "Cannot connect to " + target.name + " (" + e.what() + ")";
    return false;
  }
  std::lock_guard<std::mutex> lk(outputs_mutex_);
  outputs_.push_back(unit);
  return true;
}

bool PortCore::adoptReversedInput(const std::string& peer, std::shared_ptr<TcpStream> stream,
                                  Carrier carrier, std::string* why) {
  if (!open_ || !opts_.allow_outputs) {
    if (why) *why = open_ ? "Outputs not allowed" : "port is not open";
    return false;
  }
  removeOutput(peer);
  if (outputCount() >= opts_.max_outputs) {
    if (why) *why = "RPC output already connected";
    return false;
  }
  auto unit = std::make_shared<OutputUnit>(
      peer, Contact{peer, stream->remote().host, stream->remote().port, "tcp"}, carrier, opts_);
  unit->adopt(std::move(stream));
  std::lock_guard<std::mutex> lk(outputs_mutex_);
  outputs_.push_back(unit);
  return true;
}

bool PortCore::removeOutput(const std::string& target) {
  std::shared_ptr<OutputUnit> found;
  {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    auto it = std::find_if(outputs_.begin(), outputs_.end(),
                           [&](const auto& u) { return u->target() == target; });
    if (it == outputs_.end()) return false;
    found = *it;
    outputs_.erase(it);
  }
  found->stop();
  return true;
}

bool PortCore::removeInput(const std::string& source) {
  bool any = false;
  std::lock_guard<std::mutex> lk(inputs_mutex_);
  for (auto& in : inputs_) {
    if (in->ready && !in->done && in->sender == source && in->stream) {
      in->stream->request_close();
      any = true;
    }
  }
  return any;
}

std::vector<std::string> PortCore::outputNames() const {
  std::lock_guard<std::mutex> lk(outputs_mutex_);
  std::vector<std::string> v;
  for (auto& u : outputs_)
    if (!u->failed()) v.push_back(u->target());
  return v;
}

std::vector<std::string> PortCore::inputNames() const {
  std::lock_guard<std::mutex> lk(inputs_mutex_);
  std::vector<std::string> v;
  for (auto& in : inputs_)
    if (in->ready && !in->done) v.push_back(in->sender);
  return v;
}

std::size_t PortCore::outputCount() const { return outputNames().size(); }
std::size_t PortCore::inputCount() const { return inputNames().size(); }

std::vector<std::shared_ptr<OutputUnit>> PortCore::snapshotOutputs() {
  std::vector<std::shared_ptr<OutputUnit>> failed, live;
  {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    for (auto& u : outputs_) (u->failed() ? failed : live).push_back(u);
    if (!failed.empty()) outputs_ = live;
  }
  for (auto& u : failed) {
    log_warn(name_ + ": dropped output to " + u->target() + ": " + u->failure());
    u->stop();
  }
  return live;
}

void PortCore::dropOutput(const std::shared_ptr<OutputUnit>& u, const std::string& reason) {
  log_warn(name_ + ": dropped output to " + u->target() + ": " + reason);
  {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    outputs_.erase(std::remove(outputs_.begin(), outputs_.end(), u), outputs_.end());
  }
  u->stop();
}

std::size_t PortCore::write(std::string_view object, const std::string& envelope) {
  std::size_t n = 0;
  for (auto& u : snapshotOutputs()) {
    try {
      u->send(object, envelope, nullptr);
      ++n;
    } catch (const std::exception& e) {
      dropOutput(u, e.what());
    }
  }
  return n;
}

std::size_t PortCore::writeBackground(std::shared_ptr<const std::string> object,
                                      const std::string& envelope, bool strict) {
  std::size_t n = 0;
  for (auto& u : snapshotOutputs()) {
    if (strict) u->wait_idle();
    if (u->post(object, envelope)) {
      ++n;
    } else {
      log_debug(name_ + ": skipping " + u->target() + " (still sending the previous message)");
    }
  }
  return n;
}

void PortCore::waitForWrites() {
  for (auto& u : snapshotOutputs()) u->wait_idle();
}

bool PortCore::request(std::string_view object, const std::string& envelope, Bottle& reply,
                       std::string* why) {
  auto outs = snapshotOutputs();
  if (outs.empty()) {
    if (why) *why = "no connection";
    return false;
  }
  try {
    outs.front()->send(object, envelope, &reply);
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    dropOutput(outs.front(), e.what());
    return false;
  }
}

std::string text_reply_lines(const Bottle& reply, TextReplies style) {
  if (style == TextReplies::as_is) return reply.toString() + "\r\n";
  if (reply.empty()) return {};
  // YARP compares the head's plain text (Value::toString, no brackets or quotes) with "many":
  // the vocab [many] and the string "many" both count.
  const Value& head = reply.get(0);
  const bool many = (head.isVocab32() && head.toString() == "[many]") ||
                    (head.isString() && head.asString() == "many");
  if (!many) return reply.toString() + "\r\n";
  std::string out;
  for (std::size_t i = 1; i < reply.size(); ++i) {
    const Value& v = reply.get(i);
    if (v.isList()) {
      out += v.asList()->toString();
    } else {
      Bottle one;
      one.add(v);
      out += one.toString();
    }
    out += "\r\n";
  }
  return out;
}

}  // namespace vtloc::ports
