// urdfdom's parser with its reasons: urdf::parseURDF reports what is wrong (a missing tag, an
// XML syntax error with its line) only through console_bridge's log and returns null. Private
// to the mbd layer (urdfdom stays out of its public headers).
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace vp::mbd {

// The parsed model; MbdError "<origin>: malformed URDF: <urdfdom's messages>" when urdfdom
// refuses it. console_bridge's output handler is restored afterwards.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& urdf_xml, const std::string& origin);

}  // namespace vp::mbd
