// The P2OS packet parser and SIP decoder fed arbitrary robot bytes with
// arbitrary arrival times: packets stay within their limits, every packet
// checks out, decoded SIPs stay within their arrays.
#include "hal/p2os/packet.h"
#include "hal/p2os/sip.h"
#include "tests/fuzz/fuzz_input.h"

using namespace safepath::hal::p2os;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  safepath::fuzz::FuzzInput in(data, size);
  PacketParser parser;
  std::uint64_t now_us = 0;
  while (!in.empty()) {
    const std::uint8_t control = in.byte();
    now_us += (control & 0x80) ? 150000 : 1000;  // now and then a stall beyond the byte time-out
    const std::uint8_t* bytes = nullptr;
    const std::size_t n = in.take(1 + (control & 0x3F), bytes);
    for (std::size_t i = 0; i < n; ++i) {
      if (parser.feed(bytes[i], now_us) != PacketParser::Result::packet) continue;
      const Packet& p = parser.packet();
      SAFEPATH_FUZZ_CHECK(p.size <= kMaxDataBytes);
      Sip sip;
      if (decode_sip(p, sip)) {
        SAFEPATH_FUZZ_CHECK(sip.reading_count <= kMaxSipReadings);
        SAFEPATH_FUZZ_CHECK(p.size >= sip_offset::kReadings + 3 * sip.reading_count);
      }
      // A packet the parser accepted frames back to the same bytes' checksum.
      PacketWriter w(p.type);
      for (std::size_t k = 0; k < p.size; ++k) w.u8(p.data[k]);
      const std::uint8_t* framed = w.finish();
      PacketParser again;
      PacketParser::Result r = PacketParser::Result::need_more;
      for (std::size_t k = 0; k < w.size(); ++k) r = again.feed(framed[k], 0);
      SAFEPATH_FUZZ_CHECK(r == PacketParser::Result::packet);
    }
  }
  return 0;
}
