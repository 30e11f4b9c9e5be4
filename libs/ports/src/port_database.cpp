#include "port_database.h"

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/name_config.h"

namespace vtloc::ports {

namespace {
constexpr const char* kHeader = "# vtloc-server port database, one registration per line";

NameRegistry::Saved parse_record(const std::string& line) {
  const Bottle b = Bottle::fromString(line);
  if (b.size() < 4 || !b.get(0).isString() || !b.get(1).isString() || !b.get(2).isInteger() ||
      !b.get(3).isString())
    throw std::runtime_error("expected: name host port carrier (key value...)...");
  NameRegistry::Saved r;
  r.contact =
      Contact{b.get(0).asString(), b.get(1).asString(), b.get(2).asInt32(), b.get(3).asString()};
  if (!is_valid_port_name(r.contact.name) || r.contact.port <= 0 || r.contact.port > 65535)
    throw std::runtime_error("not a port registration: " + line);
  for (std::size_t i = 4; i < b.size(); ++i) {
    const Bottle* p = b.get(i).asList();
    if (!p || p->size() == 0 || !p->get(0).isString())
      throw std::runtime_error("a property must be a list (key value...)");
    std::vector<std::string>& values = r.properties[p->get(0).asString()];
    for (std::size_t k = 1; k < p->size(); ++k) values.push_back(p->get(k).asString());
  }
  return r;
}
}  // namespace

void save_port_database(const std::filesystem::path& file,
                        const std::vector<NameRegistry::Saved>& records) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out << kHeader << '\n';
    for (const NameRegistry::Saved& r : records) {
      Bottle b;
      b.addString(r.contact.name);
      b.addString(r.contact.host);
      b.addInt32(r.contact.port);
      b.addString(r.contact.carrier);
      for (const auto& [key, values] : r.properties) {
        Bottle& p = b.addList();
        p.addString(key);
        for (const std::string& v : values) p.addString(v);
      }
      out << b.toString() << '\n';
    }
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw std::runtime_error("cannot replace " + file.string() + ": " + ec.message());
}

std::vector<NameRegistry::Saved> load_port_database(const std::filesystem::path& file) {
  std::vector<NameRegistry::Saved> out;
  std::ifstream in(file);
  if (!in) {
    if (!std::filesystem::exists(file)) return out;
    throw std::runtime_error("cannot read " + file.string());
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    try {
      out.push_back(parse_record(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace vtloc::ports
