#pragma once
// A name server speaking YARP's protocol (§1.2-1.5), so stock YARP tools work against it:
// NAME_SER line connections (prefix skipped by byte count, replies ending in
// "*** end of message" or a "[" line, the client closes first), and ordinary port
// connections (yarp rpc /root) whose Bottles are the same commands.

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {

struct NameServerOptions {
  std::string ip = "127.0.0.1";  // bind address; loopback unless asked
  int port = 10000;              // 0: the OS picks
  std::string name_space = "/root";
};

class NameServer {
 public:
  explicit NameServer(NameServerOptions opts);
  ~NameServer();
  void start();  // throws std::runtime_error if it cannot listen
  void stop();
  NameServerAddress address() const;

  struct Reply {
    std::vector<std::string> lines;  // without line ends
    bool terminator = true;          // append "*** end of message"
  };
  // One command (already parsed, NAME_SERVER prefix removed); `peer` is the client's IP.
  Reply handle(const Bottle& cmd, const std::string& peer);
  // The exact bytes sent back for one request line on a NAME_SER connection.
  std::string replyText(std::string_view line, const std::string& peer);

 private:
  struct Record {
    Contact contact;
    std::map<std::string, std::vector<std::string>> props;
  };
  int allocatePort();
  std::string propertyLine(const std::string& name, const std::string& key);
  void serveLines(TcpStream& s);

  NameServerOptions opts_;
  PortCore port_;
  std::mutex m_;
  std::map<std::string, Record> records_;
};

}  // namespace vtloc::ports
