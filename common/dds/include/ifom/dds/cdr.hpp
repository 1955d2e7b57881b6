// A sample's CDR bytes (encapsulation header included) and back, as the DDS wire and the
// taps carry them (ifom/common/tap.hpp): one rule for the taps, the recorder's merge and
// the OC's journal.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace ifom::dds {

// The CDR of `sample`, serialized into a zeroed buffer (the padding as on the wire, so
// equal samples give equal bytes); nullopt when the type cannot serialize it.
template <class PubSub>
std::optional<std::vector<std::uint8_t>> to_cdr(PubSub &type, typename PubSub::type &sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    return std::nullopt;
  }
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

// Deserializes CDR bytes into `data`; false when they are no sample of the type.
template <class PubSub>
bool from_cdr(PubSub &type, const std::vector<std::uint8_t> &cdr, typename PubSub::type &data) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  return type.deserialize(&payload, &data);
}

} // namespace ifom::dds
