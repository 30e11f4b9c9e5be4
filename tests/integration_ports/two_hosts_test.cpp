// Two "hosts": network namespaces A (10.23.0.1, 10.24.0.1) and B (10.23.0.2, 10.24.0.2) joined by
// a veth pair, both made by the test (`unshare --net`), the pair created from inside A: no
// interface or address of the machine's own namespace is touched, and everything goes away with
// the processes (SIGKILL by the kernel if the test dies: setpriv --pdeathsig). vtloc-server runs
// in A, a reader in B and a writer in A: with yarp.conf naming the server at 10.23.0.1 each port
// binds and registers the address that reaches it; YARP_IP chooses another interface; without
// configuration everything stays on 127.0.0.1. Needs root (CAP_SYS_ADMIN, CAP_NET_ADMIN).
#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <filesystem>
#include <future>

#include "fixture.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::test {
namespace {
namespace fs = std::filesystem;

std::string find_tool(const std::string& name) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/sbin", "/bin"})
    if (::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  return "";
}

std::string net_ns_of(const std::string& proc) {
  std::error_code ec;
  return fs::read_symlink(proc + "/ns/net", ec).string();
}

class TwoHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0)
      GTEST_SKIP() << "needs root (CAP_SYS_ADMIN and CAP_NET_ADMIN) to make network namespaces";
    for (const char* t : {"ip", "unshare", "nsenter", "setpriv", "sleep"}) {
      tools_[t] = find_tool(t);
      if (tools_[t].empty()) GTEST_SKIP() << "no `" << t << "` (iproute2, util-linux) found";
    }
    bin_ = build_bin_dir();
    home_ = fresh_test_dir("vtloc-2h-");
    a_ = make_namespace();
    b_ = make_namespace();
    if (!a_ || !b_) GTEST_SKIP() << "`unshare --net` failed here (no CAP_SYS_ADMIN?)";
    const std::string ip = tools_["ip"];
    if (run_in(*a_, {ip, "link", "add", "vtA", "type", "veth", "peer", "name", "vtB", "netns",
                     std::to_string(b_->pid())}) != 0)
      GTEST_SKIP() << "cannot create a veth pair here (`ip link add ... type veth` failed)";
    auto configure = [&](const ChildProcess& ns, const std::string& dev, const std::string& last) {
      ASSERT_EQ(run_in(ns, {ip, "link", "set", "lo", "up"}), 0);
      ASSERT_EQ(run_in(ns, {ip, "addr", "add", "10.23.0." + last + "/24", "dev", dev}), 0);
      ASSERT_EQ(run_in(ns, {ip, "addr", "add", "10.24.0." + last + "/24", "dev", dev}), 0);
      ASSERT_EQ(run_in(ns, {ip, "link", "set", dev, "up"}), 0);
    };
    configure(*a_, "vtA", "1");
    configure(*b_, "vtB", "2");
  }
  void TearDown() override {
    // Processes in the namespaces first, then the holders: the namespaces and the veth pair
    // vanish with their last process.
    processes_.clear();
    a_.reset();
    b_.reset();
    if (!home_.empty()) fs::remove_all(home_);
  }

  // A process that holds a new network namespace (its /proc/PID/ns/net); nullptr if unshare
  // failed.
  std::unique_ptr<ChildProcess> make_namespace() {
    ChildOptions o;
    o.pipe_stdin = false;
    auto holder = std::make_unique<ChildProcess>(
        std::vector<std::string>{tools_["setpriv"], "--pdeathsig", "KILL", "--", tools_["unshare"],
                                 "--net", "--", tools_["sleep"], "infinity"},
        o);
    const std::string proc = "/proc/" + std::to_string(holder->pid());
    for (int i = 0; i < 200; ++i) {
      if (holder->wait(0) != -1) return nullptr;  // unshare exited: not allowed here
      if (net_ns_of(proc) != net_ns_of("/proc/self") && !net_ns_of(proc).empty()) return holder;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return nullptr;
  }
  std::vector<std::string> nsenter(const ChildProcess& ns, const std::vector<std::string>& argv) {
    std::vector<std::string> full{tools_["nsenter"],
                                  "--net=/proc/" + std::to_string(ns.pid()) + "/ns/net",
                                  "--",
                                  tools_["setpriv"],
                                  "--pdeathsig",
                                  "KILL",
                                  "--"};
    full.insert(full.end(), argv.begin(), argv.end());
    return full;
  }
  int run_in(const ChildProcess& ns, const std::vector<std::string>& argv) {
    ChildOptions o;
    o.pipe_stdin = false;
    ChildProcess p(nsenter(ns, argv), o);
    return p.wait(20000);
  }
  // A vtloc program in `ns`, with the test's YARP_CONFIG_HOME and YARP_IP ("" is unset).
  ChildProcess& start_in(const ChildProcess& ns, std::vector<std::string> argv,
                         const std::string& yarp_ip = "") {
    argv[0] = (bin_ / argv[0]).string();
    ChildOptions o;
    o.env = {
        {"YARP_CONFIG_HOME", home_.string()}, {"VTLOC_PORTS_LOG", "warn"}, {"YARP_IP", yarp_ip}};
    processes_.push_back(std::make_unique<ChildProcess>(nsenter(ns, argv), o));
    return *processes_.back();
  }
  // vtloc-server in `ns`: its address from its --json line.
  ports::NameServerAddress start_server(const ChildProcess& ns, std::vector<std::string> options) {
    std::vector<std::string> argv{"vtloc-server", "--socket", "0", "--write", "--json"};
    argv.insert(argv.end(), options.begin(), options.end());
    const std::string line = start_in(ns, argv).read_line();
    if (line.empty()) return {};
    const auto j = nlohmann::json::parse(line);
    return {j["host"], j["port"].get<int>(), "yarp"};
  }
  // Runs `f` in a thread inside `ns` (setns changes only the calling thread's network): the
  // sockets it opens are that namespace's.
  template <class F>
  auto in_namespace(const ChildProcess& ns, F f) -> decltype(f()) {
    std::packaged_task<decltype(f())()> task([&] {
      const std::string path = "/proc/" + std::to_string(ns.pid()) + "/ns/net";
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0 || ::setns(fd, CLONE_NEWNET) != 0) {
        if (fd >= 0) ::close(fd);
        throw std::runtime_error("cannot enter " + path);
      }
      ::close(fd);
      return f();
    });
    auto result = task.get_future();
    std::thread(std::move(task)).join();
    return result.get();
  }
  // The registration of `name`, asked from `ns` (bounded wait).
  std::optional<ports::Contact> registered(const ChildProcess& ns,
                                           const ports::NameServerAddress& server,
                                           const std::string& name) {
    return in_namespace(ns, [&]() -> std::optional<ports::Contact> {
      ports::NameClient nc(server);
      for (int i = 0; i < scaled_attempts(400); ++i) {
        if (auto c = nc.query(name)) return c;
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
      }
      return std::nullopt;
    });
  }
  // Whether anything in `ns` accepts a TCP connection at host:port.
  bool accepts(const ChildProcess& ns, const std::string& host, int port) {
    return in_namespace(ns, [&] {
      try {
        ports::TcpStream::connect({host, port}, std::chrono::milliseconds(1000));
        return true;
      } catch (const std::exception&) {
        return false;
      }
    });
  }
  // A reader in `reader_ns` and a writer in `writer_ns`, connected by name; the Bottle goes
  // across. Returns the two registrations.
  std::pair<ports::Contact, ports::Contact> send_across(const ChildProcess& reader_ns,
                                                        const ChildProcess& writer_ns,
                                                        const ports::NameServerAddress& server,
                                                        const std::string& reader_ip = "",
                                                        const std::string& writer_ip = "") {
    ChildProcess& reader = start_in(reader_ns, {"vtloc", "read", "/r", "--count", "1"}, reader_ip);
    const auto r = registered(reader_ns, server, "/r");
    if (!r) {
      ADD_FAILURE() << "/r never registered";
      return {};
    }
    ChildProcess& writer = start_in(writer_ns, {"vtloc", "write", "/w", "/r"}, writer_ip);
    writer.write("hello (from 42)\n");
    EXPECT_EQ(reader.read_line(), "hello (from 42)");
    const auto w = registered(writer_ns, server, "/w");
    writer.close_stdin();
    EXPECT_EQ(writer.wait(20000), 0);
    EXPECT_EQ(reader.wait(20000), 0);
    return {*r, w ? *w : ports::Contact{}};
  }

  std::map<std::string, std::string> tools_;
  fs::path bin_, home_;
  std::unique_ptr<ChildProcess> a_, b_;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

TEST_F(TwoHosts, YarpConfNamingAServerOnTheLinkGivesEachPortItsAddressOnIt) {
  const auto server = start_server(*a_, {"--ip", "10.23.0.1"});
  ASSERT_EQ(server.host, "10.23.0.1");
  ASSERT_EQ(file_text(home_ / "yarp.conf"), "10.23.0.1 " + std::to_string(server.port) + " yarp\n");
  const auto [r, w] = send_across(*b_, *a_, server);
  // Each registered where the name server sees it, as yarpserver registers a YARP port's "...".
  EXPECT_EQ(r.host, "10.23.0.2");
  EXPECT_EQ(w.host, "10.23.0.1");
}

TEST_F(TwoHosts, ThePortListensOnlyWhereItIsRegistered) {
  const auto server = start_server(*a_, {"--ip", "10.23.0.1"});
  ChildProcess& reader = start_in(*b_, {"vtloc", "read", "/r"});
  const auto r = registered(*b_, server, "/r");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->host, "10.23.0.2");
  EXPECT_TRUE(accepts(*a_, "10.23.0.2", r->port));
  EXPECT_FALSE(accepts(*b_, "127.0.0.1", r->port));  // not bound to every interface
  EXPECT_FALSE(accepts(*a_, "10.24.0.2", r->port));
  reader.signal(SIGTERM);
  reader.wait(20000);
}

TEST_F(TwoHosts, YarpIpChoosesTheInterfaceByPrefix) {
  const auto server = start_server(*a_, {"--ip", "10.23.0.1"});
  // YARP_IP is a prefix of a local address (YARP's NameClient::registerName), and overrides the
  // address towards the name server.
  const auto [r, w] = send_across(*b_, *a_, server, "10.24", "10.24.0.1");
  EXPECT_EQ(r.host, "10.24.0.2");
  EXPECT_EQ(w.host, "10.24.0.1");
  // An address the machine does not have: the port does not open, and says why.
  ChildOptions o;
  o.env = {{"YARP_CONFIG_HOME", home_.string()}, {"YARP_IP", "192.168."}};
  o.stderr_path = (home_ / "err.txt").string();
  ChildProcess bad(nsenter(*b_, {(bin_ / "vtloc").string(), "read", "/bad"}), o);
  EXPECT_NE(bad.wait(20000), 0);
  EXPECT_NE(file_text(home_ / "err.txt").find("YARP_IP=192.168."), std::string::npos)
      << file_text(home_ / "err.txt");
}

TEST_F(TwoHosts, WithoutConfigurationEverythingStaysOnLoopback) {
  // vtloc-server's default, in a namespace that has a non-loopback interface too.
  const auto server = start_server(*a_, {});
  ASSERT_EQ(server.host, "127.0.0.1");
  const auto [r, w] = send_across(*a_, *a_, server);
  EXPECT_EQ(r.host, "127.0.0.1");
  EXPECT_EQ(w.host, "127.0.0.1");
  EXPECT_FALSE(accepts(*b_, "10.23.0.1", server.port));  // the server is not on the link either
}

}  // namespace
}  // namespace vtloc::test
