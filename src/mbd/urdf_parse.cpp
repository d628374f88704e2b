#include "urdf_parse.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "virtual_planter/mbd/mbd_error.hpp"

namespace vp::mbd {

namespace {

// Collects urdfdom's warnings and errors during one parse.
class Collector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& urdf_xml, const std::string& origin) {
  Collector collector;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  std::string failure;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (model) return model;
  if (failure.empty()) failure = collector.messages;
  if (failure.empty()) failure = "urdfdom could not parse it and gave no reason";
  throw MbdError(origin + ": malformed URDF: " + failure);
}

}  // namespace vp::mbd
