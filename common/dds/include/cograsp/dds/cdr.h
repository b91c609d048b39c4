#pragma once
/// @file
/// CDR (de)serialisation of a message through its generated PubSubType, the
/// very code DDS runs on the wire (used by tests and tools).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cograsp/dds/topics.h"

namespace cograsp {
namespace dds {

/// Serialises `message` (encapsulation header included) as DDS would send it;
/// throws std::runtime_error if the PubSubType refuses.
template <class T>
std::vector<std::uint8_t> ToCdr(const T& message) {
  typename MessageTraits<T>::PubSubType type;
  T copy = message;
  const std::uint32_t size = type.getSerializedSizeProvider(&copy)();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!type.serialize(&copy, &payload)) throw std::runtime_error("cdr: cannot serialise");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

/// Deserialises bytes made by ToCdr; empty if they do not parse.
template <class T>
std::optional<T> FromCdr(const std::vector<std::uint8_t>& bytes) {
  typename MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T message;
  if (!type.deserialize(&payload, &message)) return std::nullopt;
  return message;
}

}  // namespace dds
}  // namespace cograsp
