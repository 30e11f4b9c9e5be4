// YARP's port authentication end to end: with an auth.conf in YARP_CONFIG_HOME, vtloc-server,
// vtloc tools and this process authenticate every connection; a peer without the key gets the
// first nonce and nothing else, one with another key is refused with a clear error. One test per
// binary: a process reads auth.conf once, at its first connection.
#include <gtest/gtest.h>

#include <fstream>

#include "fixture.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/port_auth.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::test {
namespace {

constexpr const char* kKey = "vtloc test key";

TEST_F(YarpEnv, AuthenticatedNetworkRefusesPeersWithoutTheKey) {
  namespace fs = std::filesystem;
  // The name server started by the fixture has no key: restart it with one, on its socket.
  server_->signal(SIGTERM);
  server_->wait();
  std::ofstream(home_ / "auth.conf") << "[AUTH]\nkey \"" << kKey << "\"\n";
  server_ = start({"vtloc-server", "--socket", std::to_string(addr_.port), "--write", "--json"});
  server_->read_line();
  ASSERT_TRUE(ports::PortAuth::process().enabled()) << "this process did not read auth.conf";

  // Tools and this process, all with the key: registration, lookup and RPC work.
  auto echo = start({"vtloc", "rpcserver", "/auth/echo", "--echo"});
  ASSERT_TRUE(wait_registered("/auth/echo"));
  auto rpc = start({"vtloc", "rpc", "/auth/echo"});
  rpc->write("hello 1\n");
  EXPECT_EQ(rpc->read_line(), "hello 1");
  rpc->close_stdin();
  EXPECT_EQ(rpc->wait(), 0);
  ports::RpcClient client;
  client.open("/auth/client", port_options());
  ASSERT_TRUE(client.connect("/auth/echo"));
  ports::Bottle reply;
  ASSERT_TRUE(client.write(ports::Bottle::fromString("in process"), reply));
  EXPECT_EQ(reply.toString(), "in process");

  // A peer without the key: the server speaks first (nonce, then its digest under the key) and
  // drops the connection when the answer is not a valid digest.
  auto raw = ports::TcpStream::connect({addr_.host, addr_.port}, std::chrono::milliseconds(3000));
  raw->set_timeout(std::chrono::milliseconds(20000));
  const std::string first = raw->read_exact(ports::kAuthNonceSize + ports::kAuthDigestSize);
  const ports::AuthDigest d = ports::hmac_sha256(kKey, first.substr(0, ports::kAuthNonceSize));
  EXPECT_EQ(first.substr(ports::kAuthNonceSize),
            std::string(reinterpret_cast<const char*>(d.data()), d.size()));
  raw->write("NAME_SERVER list\n" + std::string(23, ' '));  // 40 bytes that are not a digest
  EXPECT_THROW(raw->read_exact(1), ports::ConnectionClosed) << "the server answered a stranger";

  // A client with another key: a one-line error, non-zero exit.
  const fs::path other = home_ / "other";
  fs::create_directories(other);
  fs::copy_file(home_ / "yarp.conf", other / "yarp.conf");
  std::ofstream(other / "auth.conf") << "[AUTH]\nkey \"guess\"\n";
  ChildOptions options;
  options.env = {{"YARP_CONFIG_HOME", other.string()}};
  options.stderr_path = (home_ / "other.err").string();
  ChildProcess wrong({(bin_ / "vtloc").string(), "name", "list"}, options);
  EXPECT_EQ(wrong.wait(30000 * timeout_scale()), 1);
  EXPECT_NE(file_text(home_ / "other.err").find("authentication failed"), std::string::npos)
      << file_text(home_ / "other.err");
  EXPECT_TRUE(ports::NameClient(addr_).query("/auth/echo")) << "the server stopped answering";
  echo->signal(SIGTERM);
  EXPECT_EQ(echo->wait(), 0);
}

}  // namespace
}  // namespace vtloc::test
