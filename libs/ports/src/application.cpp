#include "vtloc/ports/application.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "ini_read_file.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/ini_suggest.h"

namespace vtloc::ports {
namespace {

using tinyxml2::XMLElement;

class Loader {
 public:
  explicit Loader(std::string file) : file_(std::move(file)) {}

  Application load(std::string_view xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
      throw ConfigError(file_, doc.ErrorLineNum(),
                        std::string("malformed XML: ") + doc.ErrorName() + " " +
                            (doc.ErrorStr() ? doc.ErrorStr() : ""));
    }
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string_view(root->Name()) != "application") {
      throw ConfigError(file_, root ? root->GetLineNum() : 0,
                        "the root element must be <application>");
    }
    return application(*root);
  }

 private:
  [[noreturn]] void fail(const XMLElement& e, const std::string& problem) const {
    throw ConfigError(file_, e.GetLineNum(), "<" + std::string(e.Name()) + ">: " + problem);
  }

  void check_children(const XMLElement& parent, const std::vector<std::string>& known) const {
    for (const XMLElement* c = parent.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        fail(*c, "unknown element inside <" + std::string(parent.Name()) + ">" +
                     did_you_mean(name, known));
      }
    }
  }

  // `$ENV{X}` from the environment, `${x}` from <var>; anything else is kept literally.
  std::string expand(const XMLElement& e, std::string_view text) const {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const bool env = text.substr(i, 5) == "$ENV{";
      const bool var = !env && text.substr(i, 2) == "${";
      if (!env && !var) {
        out += text[i];
        continue;
      }
      const std::size_t open = i + (env ? 5 : 2);
      const std::size_t close = text.find('}', open);
      if (close == std::string_view::npos)
        fail(e, "unterminated variable in '" + std::string(text) + "'");
      const std::string name(text.substr(open, close - open));
      if (env) {
        const char* value = std::getenv(name.c_str());
        if (value == nullptr) fail(e, "environment variable '" + name + "' is not set");
        out += value;
      } else {
        auto it = vars_.find(name);
        if (it == vars_.end()) fail(e, "undefined variable '${" + name + "}'");
        out += it->second;
      }
      i = close;
    }
    return out;
  }

  // Trimmed, expanded text of an element (nested markup is not allowed in leaf fields).
  std::string text(const XMLElement& e) const {
    if (e.FirstChildElement() != nullptr) fail(e, "expected text, found a child element");
    const char* raw = e.GetText();
    std::string_view s = raw ? raw : "";
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    s = s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
    return expand(e, s);
  }

  std::string attribute(const XMLElement& e, const char* name) const {
    const char* value = e.Attribute(name);
    return value ? expand(e, value) : std::string();
  }

  double seconds(const XMLElement& e, const std::string& value) const {
    char* end = nullptr;
    const double s = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(s >= 0.0)) {
      fail(e, "expected a non-negative number of seconds, got '" + value + "'");
    }
    return s;
  }

  bool boolean(const XMLElement& e, const char* name) const {
    const std::string v = attribute(e, name);
    if (v.empty() || v == "false") return false;
    if (v == "true") return true;
    fail(e, std::string("attribute ") + name + " must be true or false, got '" + v + "'");
  }

  std::vector<AppPortDependency> dependencies(const XMLElement& e) const {
    check_children(e, {"port"});
    std::vector<AppPortDependency> out;
    for (const XMLElement* p = e.FirstChildElement("port"); p; p = p->NextSiblingElement("port")) {
      AppPortDependency d;
      d.port = text(*p);
      if (d.port.empty()) fail(*p, "empty port name");
      const std::string timeout = attribute(*p, "timeout");
      if (!timeout.empty()) d.timeout = seconds(*p, timeout);
      d.request = attribute(*p, "request");
      d.reply = attribute(*p, "reply");
      out.push_back(std::move(d));
    }
    return out;
  }

  std::vector<std::pair<std::string, std::string>> environment(const XMLElement& e) const {
    std::vector<std::pair<std::string, std::string>> out;
    std::stringstream all(text(e));
    std::string item;
    while (std::getline(all, item, ';')) {
      if (item.find_first_not_of(" \t") == std::string::npos) continue;
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) fail(e, "expected NAME=value, got '" + item + "'");
      out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return out;
  }

  void ensure(const XMLElement& e, AppModule& m) const {
    check_children(e, {"wait", "restart"});
    if (const XMLElement* r = e.FirstChildElement("restart")) {
      const std::string policy = text(*r);
      if (policy == "never") {
        m.restart = AppModule::Restart::never;
      } else if (policy == "on-failure") {
        m.restart = AppModule::Restart::on_failure;
      } else if (policy == "always") {
        m.restart = AppModule::Restart::always;
      } else {
        fail(*r, "expected never, on-failure or always, got '" + policy + "'");
      }
      if (const std::string max = attribute(*r, "max"); !max.empty()) {
        char* end = nullptr;
        const long n = std::strtol(max.c_str(), &end, 10);
        if (*end != '\0' || n < 0 || n > 1000)
          fail(*r, "attribute max must be a count from 0 to 1000, got '" + max + "'");
        m.max_restarts = static_cast<int>(n);
      }
    }
    for (const XMLElement* w = e.FirstChildElement("wait"); w; w = w->NextSiblingElement("wait")) {
      const std::string when = attribute(*w, "when");
      const double s = seconds(*w, text(*w));
      if (when.empty() || when == "start") {
        m.wait_start = s;
      } else if (when == "stop") {
        m.wait_stop = s;
      } else {
        fail(*w, "attribute when must be start or stop, got '" + when + "'");
      }
    }
  }

  AppModule module(const XMLElement& e) const {
    check_children(
        e, {"name", "parameters", "node", "prefix", "environment", "workdir", "stdio", "display",
            "deployer", "rank", "dependencies", "ensure", "portmap", "geometry", "description"});
    AppModule m;
    m.line = e.GetLineNum();
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      if (n == "name")
        m.name = text(*c);
      else if (n == "parameters")
        m.parameters = text(*c);
      else if (n == "node")
        m.node = text(*c);
      else if (n == "prefix")
        m.prefix = text(*c);
      else if (n == "environment")
        m.environment = environment(*c);
      else if (n == "workdir")
        m.workdir = text(*c);
      else if (n == "stdio")
        m.stdio = text(*c);
      else if (n == "display")
        m.display = text(*c);
      else if (n == "deployer")
        m.deployer = text(*c);
      else if (n == "dependencies")
        m.dependencies = dependencies(*c);
      else if (n == "ensure")
        ensure(*c, m);
    }
    if (m.name.empty()) fail(e, "missing or empty <name> (the executable)");
    if (m.node.empty()) m.node = "localhost";
    return m;
  }

  AppConnection connection(const XMLElement& e) const {
    check_children(e, {"from", "to", "output", "input", "protocol", "geometry"});
    AppConnection c;
    c.line = e.GetLineNum();
    c.persist = boolean(e, "persist");
    c.qos = attribute(e, "qos");
    c.id = attribute(e, "id");
    for (const XMLElement* x = e.FirstChildElement(); x; x = x->NextSiblingElement()) {
      const std::string_view n = x->Name();
      if (n == "from" || n == "output") {
        c.from = text(*x);
        c.from_external = boolean(*x, "external");
      } else if (n == "to" || n == "input") {
        c.to = text(*x);
        c.to_external = boolean(*x, "external");
      } else if (n == "protocol") {
        c.protocol = text(*x);
      }
    }
    if (c.from.empty()) fail(e, "missing or empty <from>");
    if (c.to.empty()) fail(e, "missing or empty <to>");
    return c;
  }

  AppInclude include(const XMLElement& e) const {
    check_children(e, {"name", "prefix"});
    AppInclude inc;
    inc.line = e.GetLineNum();
    if (const XMLElement* n = e.FirstChildElement("name")) inc.name = text(*n);
    if (const XMLElement* p = e.FirstChildElement("prefix")) inc.prefix = text(*p);
    if (inc.name.empty()) fail(e, "nested application without <name>");
    return inc;
  }

  Application application(const XMLElement& root) {
    check_children(root, {"name", "description", "version", "authors", "var", "dependencies",
                          "module", "application", "arbitrator", "connection"});
    Application app;
    app.file = file_;
    // Variables first, so that they may be used anywhere in the file.
    for (const XMLElement* v = root.FirstChildElement("var"); v; v = v->NextSiblingElement("var")) {
      const char* name = v->Attribute("name");
      if (name == nullptr || *name == '\0') fail(*v, "missing attribute name");
      vars_[name] = text(*v);
    }
    app.vars = vars_;
    for (const XMLElement* c = root.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      if (n == "name") {
        app.name = text(*c);
        std::replace(app.name.begin(), app.name.end(), ' ', '_');
      } else if (n == "description") {
        app.description = text(*c);
      } else if (n == "version") {
        app.version = text(*c);
      } else if (n == "authors") {
        check_children(*c, {"author"});
        for (const XMLElement* a = c->FirstChildElement("author"); a;
             a = a->NextSiblingElement("author")) {
          app.authors.push_back({text(*a), attribute(*a, "email")});
        }
      } else if (n == "dependencies") {
        app.dependencies = dependencies(*c);
      } else if (n == "module") {
        app.modules.push_back(module(*c));
      } else if (n == "connection") {
        app.connections.push_back(connection(*c));
      } else if (n == "application") {
        app.applications.push_back(include(*c));
      }
    }
    if (app.name.empty()) fail(root, "missing or empty <name>");
    return app;
  }

  std::string file_;
  std::map<std::string, std::string> vars_;
};

// Expands nested applications depth first. `stack` holds the names being expanded, so an
// application that includes itself (directly or through others) is refused at once; `loaded`
// resolves each name once; the output is bounded, so a file whose includes fan out (A includes
// B twice, B includes C twice, ...) is refused instead of growing exponentially.
struct Flattener {
  const std::function<Application(const std::string&)>& resolve;
  std::map<std::string, Application> loaded;
  std::vector<std::string> stack;
  Application& out;

  const Application& resolved(const std::string& name) {
    auto it = loaded.find(name);
    if (it == loaded.end()) it = loaded.emplace(name, resolve(name)).first;
    return it->second;
  }

  void expand(const Application& app, const std::string& prefix) {
    if (std::find(stack.begin(), stack.end(), app.name) != stack.end()) {
      std::string chain;
      for (const auto& n : stack) chain += n + " -> ";
      throw ConfigError(app.file, 0, "nested application includes itself: " + chain + app.name);
    }
    if (stack.size() >= kMaxApplicationNesting) {
      throw ConfigError(
          app.file, 0,
          "nested applications deeper than " + std::to_string(kMaxApplicationNesting) + " levels");
    }
    if (out.modules.size() + app.modules.size() > kMaxFlattenedEntries ||
        out.connections.size() + app.connections.size() > kMaxFlattenedEntries) {
      throw ConfigError(app.file, 0,
                        "nested applications expand to more than " +
                            std::to_string(kMaxFlattenedEntries) + " modules or connections");
    }
    stack.push_back(app.name);
    for (AppModule m : app.modules) {
      m.prefix = prefix + m.prefix;
      out.modules.push_back(std::move(m));
    }
    for (AppConnection c : app.connections) {
      if (!c.from_external) c.from = prefix + c.from;
      if (!c.to_external) c.to = prefix + c.to;
      out.connections.push_back(std::move(c));
    }
    for (const auto& inc : app.applications) {
      // A reference into std::map stays valid while expand() resolves further names.
      expand(resolved(inc.name), prefix + inc.prefix);
    }
    stack.pop_back();
  }
};

}  // namespace

Application parse_application(std::string_view xml, const std::string& file_label) {
  return Loader(file_label).load(xml);
}

Application load_application(const std::filesystem::path& file) {
  return parse_application(read_config_file(file.string(), kMaxApplicationFileBytes),
                           file.string());
}

Application flatten_application(const Application& app,
                                const std::function<Application(const std::string&)>& resolve) {
  Application out = app;
  out.modules.clear();
  out.connections.clear();
  out.applications.clear();
  Flattener flattener{resolve, {}, {}, out};
  flattener.expand(app, "");
  return out;
}

}  // namespace vtloc::ports
