// libFuzzer target: the coupling messages as they arrive from a topic. The fuzz bytes are
// deserialized with ros::serialization into virtual_planter::BodyStates and, separately, into
// virtual_planter::BodyWrenches, as roscpp does with a received message; a std::exception there
// (a buffer shorter than the message) is what roscpp catches, logs and drops. Every message
// that deserializes is converted with ros_io::from_msg (ros/conversions.hpp), which must
// neither throw nor crash.
//
// ros::serialization resizes an array to its declared length before reading its elements, so
// a length of up to 2^32 asks for up to hundreds of GB; roscpp drops that message too
// (std::bad_alloc, or the stream overrun that follows), but under AddressSanitizer operator new
// aborts instead of throwing. Such bytes never deserialize, so they are dropped here before
// ros::serialization sees them: plausible() walks the wire format (ROS 1 serialization:
// little-endian fixed-size fields, uint32-length-prefixed strings and arrays) and refuses a
// declared array longer than the bytes left could hold at the smallest size of its element.
#include <ros/serialization.h>
#include <virtual_planter/BodyStates.h>
#include <virtual_planter/BodyWrenches.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <vector>

#include "virtual_planter/ros/conversions.hpp"

namespace {

// Smallest wire sizes, bytes: Pose (7 float64), Twist and two Vector3 (6 float64), and the
// array elements (an empty string is its uint32 length).
constexpr std::size_t kPose = 56, kTwist = 48;
constexpr std::size_t kBodyState = 4 + kPose + kTwist;            // name, pose, twist
constexpr std::size_t kSeedRelease = 8 + 8 + 4 + kPose + kTwist;  // time, seed, shape, ...
constexpr std::size_t kBodyWrench = 4 + 48;                       // name, force, torque

// A cursor over the serialized bytes; every read fails at the end of the buffer.
class Wire {
 public:
  Wire(const std::uint8_t* p, std::size_t n) : p_(p), left_(n) {}
  bool skip(std::size_t n) {
    if (n > left_) return false;
    p_ += n;
    left_ -= n;
    return true;
  }
  bool u32(std::uint32_t& v) {
    if (left_ < 4) return false;
    std::memcpy(&v, p_, 4);
    return skip(4);
  }
  bool string() {
    std::uint32_t n = 0;
    return u32(n) && skip(n);
  }
  // Reads an array length; false when `n` elements of `element` bytes cannot follow.
  bool array(std::uint32_t& n, std::size_t element) { return u32(n) && n <= left_ / element; }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
};

// Header: seq, stamp (two uint32), frame_id.
bool header(Wire& w) {
  return w.skip(4 + 8) && w.string();
}

// False only when an array of the message is declared longer than the bytes could hold (a
// buffer that ends early is left to ros::serialization, which throws).
bool plausible(const std::vector<std::uint8_t>& bytes, const virtual_planter::BodyStates*) {
  Wire w(bytes.data(), bytes.size());
  std::uint32_t bodies = 0, releases = 0;
  if (!header(w) || !w.skip(8 + 8 + 8)) return true;  // step, time, duration
  if (!w.array(bodies, kBodyState)) return bodies == 0;
  for (std::uint32_t i = 0; i < bodies; ++i)
    if (!w.string() || !w.skip(kPose + kTwist)) return true;
  return w.array(releases, kSeedRelease) || releases == 0;
}

bool plausible(const std::vector<std::uint8_t>& bytes, const virtual_planter::BodyWrenches*) {
  Wire w(bytes.data(), bytes.size());
  std::uint32_t bodies = 0;
  if (!header(w) || !w.skip(8)) return true;  // step
  return w.array(bodies, kBodyWrench) || bodies == 0;
}

// True when the bytes deserialize into m.
template <typename M>
bool deserialize(std::vector<std::uint8_t>& bytes, M& m) {
  if (!plausible(bytes, &m)) return false;
  try {
    ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    ros::serialization::deserialize(in, m);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // IStream takes a non-const buffer, and roscpp's is never null, not even for an empty message
  // (reserve gives an empty copy storage too).
  std::vector<std::uint8_t> bytes(data, data + size);
  bytes.reserve(size + 1);
  virtual_planter::BodyStates states;
  if (deserialize(bytes, states)) vp::ros_io::from_msg(states);
  virtual_planter::BodyWrenches wrenches;
  if (deserialize(bytes, wrenches)) vp::ros_io::from_msg(wrenches);
  return 0;
}
