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

// Serializes `sample` into a zeroed buffer (the padding as on the wire, so equal samples
// give equal bytes) and calls on_cdr(bytes, length) with it, without a copy; false when
// the type cannot serialize it.
template <class PubSub, class OnCdr>
bool with_cdr(PubSub &type, typename PubSub::type &sample, OnCdr &&on_cdr) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    return false;
  }
  on_cdr(static_cast<const std::uint8_t *>(payload.data), static_cast<std::size_t>(payload.length));
  return true;
}

// The CDR of `sample` as with_cdr makes it, copied out; nullopt when it cannot be made.
template <class PubSub>
std::optional<std::vector<std::uint8_t>> to_cdr(PubSub &type, typename PubSub::type &sample) {
  std::vector<std::uint8_t> bytes;
  if (!with_cdr(type, sample, [&bytes](const std::uint8_t *data, std::size_t length) {
        bytes.assign(data, data + length);
      })) {
    return std::nullopt;
  }
  return bytes;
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
