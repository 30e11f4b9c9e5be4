// Faults of the name server: kill -9 and a restart on the same socket. Ports register again
// when the server comes back; with --portdb the registrations survive the restart, and those of
// ports that died meanwhile are dropped; `gc` removes registrations of ports that are gone.
#include <gtest/gtest.h>

#include <fstream>

#include "fixture.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::test {
namespace {

class NameServerRestart : public YarpEnv {
 protected:
  // Kills the name server (no chance to save or unregister anything) and starts a new one on
  // the same socket with `extra` options.
  void kill_and_restart(const std::vector<std::string>& extra = {}) {
    server_->signal(SIGKILL);
    server_->wait();
    restart(extra);
  }
  void restart(const std::vector<std::string>& extra) {
    std::vector<std::string> argv{"vtloc-server", "--socket", std::to_string(addr_.port), "--write",
                                  "--json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    server_ = start(argv);
    const auto j = nlohmann::json::parse(server_->read_line());
    ASSERT_EQ(j["port"].get<int>(), addr_.port);
  }
  // A socket number nothing listens on (taken from the OS, then released).
  static int dead_socket() {
    ports::TcpListener l("127.0.0.1", 0);
    const int port = l.port();
    l.close();
    return port;
  }
};

TEST_F(NameServerRestart, PortsRegisterAgainWhenTheServerComesBack) {
  ports::PortCore port;
  port.open("/test/kept", port_options());
  const ports::Contact mine = port.contact();
  ASSERT_TRUE(wait_registered("/test/kept"));

  kill_and_restart();  // a server without a database: it knows nothing
  ASSERT_TRUE(wait_registered("/test/kept")) << "the port never registered again";
  const std::optional<ports::Contact> now = ports::NameClient(addr_).query("/test/kept");
  ASSERT_TRUE(now);
  EXPECT_EQ(now->host, mine.host);
  EXPECT_EQ(now->port, mine.port);
  // Announced again too (just after the registration): the properties YARP tools read are back.
  std::string all;
  for (int i = 0; i < scaled_attempts(400); ++i) {
    all.clear();
    for (const auto& l : ports::NameClient(addr_).command("get /test/kept process"))
      all += l + "\n";
    if (all.find(std::to_string(::getpid())) != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_NE(all.find(std::to_string(::getpid())), std::string::npos) << all;

  // Closed: unregistered, and not registered again by the keeper.
  port.close();
  ASSERT_TRUE(wait_unregistered("/test/kept"));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // more than one check period
  EXPECT_FALSE(ports::NameClient(addr_).query("/test/kept"));
}

TEST_F(NameServerRestart, PortDatabaseKeepsRegistrationsOfLivePortsAcrossARestart) {
  const auto db = home_ / "ports.db";
  server_->signal(SIGTERM);
  server_->wait();
  restart({"--portdb", db.string()});

  // Registered by hand (no keeper behind them): only the database can bring them back.
  ports::TcpListener alive("127.0.0.1", 0);
  ports::NameClient nc(addr_);
  nc.registerName({"/test/alive", "127.0.0.1", alive.port(), "tcp"});
  nc.set_property("/test/alive", "process", {"4242"});
  nc.registerName({"/test/dead", "127.0.0.1", dead_socket(), "tcp"});
  // Written within the save period.
  bool saved = false;
  for (int i = 0; i < scaled_attempts(400) && !saved; ++i) {
    const std::string text = file_text(db);
    saved = text.find("/test/alive") != std::string::npos &&
            text.find("/test/dead") != std::string::npos && text.find("4242") != std::string::npos;
    if (!saved) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(saved) << file_text(db);

  kill_and_restart({"--portdb", db.string()});
  const std::optional<ports::Contact> back = nc.query("/test/alive");
  ASSERT_TRUE(back) << "the live port's registration was lost";
  EXPECT_EQ(back->port, alive.port());
  std::string all;
  for (const auto& l : nc.command("get /test/alive process")) all += l + "\n";
  EXPECT_NE(all.find("4242"), std::string::npos) << all;
  // The port that is gone was dropped when the server started.
  EXPECT_TRUE(wait_unregistered("/test/dead"));
  EXPECT_TRUE(nc.query("/test/alive"));
}

TEST_F(NameServerRestart, MalformedPortDatabaseIsRefusedNamingTheLine) {
  const auto db = home_ / "broken.db";
  std::ofstream(db) << "# comment\n/ok 127.0.0.1 10002 tcp\nthis is not a record\n";
  ChildOptions options;
  options.stderr_path = (home_ / "server.err").string();
  ChildProcess server({(bin_ / "vtloc-server").string(), "--socket", "0", "--portdb", db.string()},
                      options);
  EXPECT_EQ(server.wait(20000 * timeout_scale()), 1);
  const std::string err = file_text(home_ / "server.err");
  EXPECT_NE(err.find("broken.db:3"), std::string::npos) << err;
}

TEST_F(NameServerRestart, GcRemovesRegistrationsOfPortsThatAreGone) {
  ports::TcpListener alive("127.0.0.1", 0);
  ports::NameClient nc(addr_);
  nc.registerName({"/test/alive", "127.0.0.1", alive.port(), "tcp"});
  nc.registerName({"/test/dead", "127.0.0.1", dead_socket(), "tcp"});
  ASSERT_TRUE(nc.query("/test/dead"));
  std::string all;
  for (const auto& l : nc.command("gc")) all += l + "\n";
  EXPECT_NE(all.find("garbage collection done."), std::string::npos) << all;
  EXPECT_FALSE(nc.query("/test/dead"));
  EXPECT_TRUE(nc.query("/test/alive"));
  EXPECT_TRUE(nc.query("/root")) << "the server's own registration must stay";
}

}  // namespace
}  // namespace vtloc::test
