#include "engine/robot/urdf_parse.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <mutex>

namespace griplab::engine {
namespace {

/// Collects console_bridge errors; passes lower levels on to the handler it replaced.
class CapturingHandler final : public console_bridge::OutputHandler {
 public:
  CapturingHandler(console_bridge::OutputHandler* previous, std::vector<std::string>& errors)
      : previous_(previous), errors_(errors) {}

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_.push_back(text);
    } else if (previous_ != nullptr) {
      previous_->log(text, level, filename, line);
    }
  }

 private:
  console_bridge::OutputHandler* previous_;
  std::vector<std::string>& errors_;
};

std::mutex& console_mutex() {
  static std::mutex m;
  return m;
}

std::string attribute(const TiXmlElement* e, const char* name) {
  const char* v = e != nullptr ? e->Attribute(name) : nullptr;
  return v != nullptr ? v : "";
}

}  // namespace

UrdfParse parse_urdf(const std::string& xml) {
  UrdfParse out;
  const std::lock_guard lock(console_mutex());
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  CapturingHandler capture(previous, out.errors);
  console_bridge::useOutputHandler(&capture);
  try {
    out.model = urdf::parseURDF(xml);
  } catch (...) {
    console_bridge::useOutputHandler(previous);
    throw;
  }
  console_bridge::useOutputHandler(previous);
  if (!out.model && out.errors.empty()) out.errors.push_back("urdfdom rejected the file");
  return out;
}

std::optional<UrdfStructure> scan_urdf_structure(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return std::nullopt;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return std::nullopt;
  UrdfStructure out;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l != nullptr;
       l = l->NextSiblingElement("link")) {
    out.links.push_back(attribute(l, "name"));
  }
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    out.joints.push_back(JointEdge{attribute(j, "name"),
                                   attribute(j->FirstChildElement("parent"), "link"),
                                   attribute(j->FirstChildElement("child"), "link")});
  }
  return out;
}

}  // namespace griplab::engine
