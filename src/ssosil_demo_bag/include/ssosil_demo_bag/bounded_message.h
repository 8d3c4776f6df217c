#pragma once

// Reads a message of a bag as rosbag's MessageInstance::instantiate<T>() does, but through a
// stream that checks each array's length prefix against the bytes left in the message before
// the array is allocated: roscpp's deserializer resizes a vector to whatever its prefix claims
// (up to 4 G elements, zero-filled) and only then finds the message too short, so one corrupt
// 16 KB bag took 1.4 GB and seconds to refuse.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/message_instance.h>
#include <boost/make_shared.hpp>
#include <boost/shared_ptr.hpp>

namespace ssosil_demo_bag {

// A message's serialized bytes in rosbag's chunk buffer (valid until the bag reads on).
template <typename T>
struct Serialized {
  const std::uint8_t* data = nullptr;
  std::uint32_t size = 0;
};

class BoundedIStream : public ros::serialization::IStream {
 public:
  BoundedIStream(const std::uint8_t* data, std::uint32_t size)
      : IStream(const_cast<std::uint8_t*>(data), size) {}

  template <typename T>
  void next(T& t) {
    ros::serialization::deserialize(*this, t);
  }

  template <typename T, typename A>
  void next(std::vector<T, A>& v) {
    if (getLength() < 4) throw ros::serialization::StreamOverrunException("array cut short");
    std::uint32_t count;
    std::memcpy(&count, getData(), sizeof(count));
    if (static_cast<std::uint64_t>(count) * leastBytes<T>() > getLength() - 4)
      throw ros::serialization::StreamOverrunException(
          "an array of " + std::to_string(count) + " elements in the " +
          std::to_string(getLength() - 4) + " bytes left of its message");
    ros::serialization::deserialize(*this, v);
  }

 private:
  // The fewest bytes one element takes on the wire.
  template <typename T>
  static std::uint64_t leastBytes() {
    if (ros::message_traits::IsSimple<T>::value) return sizeof(T);
    if (std::is_same<T, std::string>::value) return 4;
    return 1;
  }
};

// The message as T, or null when it is of another type (as instantiate<T>() returns).
// Throws ros::serialization::StreamOverrunException for a message its bytes cannot hold.
template <typename T>
boost::shared_ptr<T> instantiateBounded(const rosbag::MessageInstance& m) {
  const auto bytes = m.instantiate<Serialized<T>>();
  if (!bytes) return nullptr;
  auto msg = boost::make_shared<T>();
  BoundedIStream stream(bytes->data, bytes->size);
  ros::serialization::deserialize(stream, *msg);
  return msg;
}

}  // namespace ssosil_demo_bag

namespace ros {
namespace message_traits {

// The wire type of T, so rosbag's type check accepts Serialized<T> exactly where it would T.
template <typename T>
struct MD5Sum<ssosil_demo_bag::Serialized<T>> {
  static const char* value() { return MD5Sum<T>::value(); }
  static const char* value(const ssosil_demo_bag::Serialized<T>&) { return value(); }
};
template <typename T>
struct DataType<ssosil_demo_bag::Serialized<T>> {
  static const char* value() { return DataType<T>::value(); }
  static const char* value(const ssosil_demo_bag::Serialized<T>&) { return value(); }
};
template <typename T>
struct Definition<ssosil_demo_bag::Serialized<T>> {
  static const char* value() { return Definition<T>::value(); }
  static const char* value(const ssosil_demo_bag::Serialized<T>&) { return value(); }
};

}  // namespace message_traits

namespace serialization {

template <typename T>
struct Serializer<ssosil_demo_bag::Serialized<T>> {
  template <typename Stream>
  inline static void read(Stream& stream, ssosil_demo_bag::Serialized<T>& m) {
    m.size = stream.getLength();
    m.data = stream.advance(m.size);
  }
};

}  // namespace serialization
}  // namespace ros
