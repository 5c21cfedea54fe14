// libFuzzer harness: the checkpoint decoder, decode_checkpoint(bytes, source) (io/states/checkpoint.h).
//
// Expected failure: std::runtime_error (the decoder names the source and what is wrong). Anything else
// escaping (std::length_error, std::bad_alloc, ...), a crash, a hang or a sanitizer report is a bug.
//
// Written against the functions' signatures only, not the byte layout, so that it keeps working when the
// format changes; regenerate the seeds with tests/fuzz/make_corpus.sh after such a change.
//
// A checkpoint that decodes must encode to the same bytes: every field is stored bit for bit in a fixed
// layout, so decoding then encoding is the identity on accepted input. (Should a format ever accept
// non-canonical bytes, e.g. any non-zero byte as `true`, define DEBRISBOX_FUZZ_NO_ROUND_TRIP.)
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "io/states/checkpoint.h"
#include "sim/checkpoint_state.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  debrisbox::Checkpoint c;
  try {
    c = debrisbox::decode_checkpoint(bytes, "fuzz");
  } catch (const std::runtime_error&) {
    return 0;
  }
  // What a resume does next with the arrays (masses from the radii); any density will do.
  const debrisbox::ParticleState s = debrisbox::checkpoint_state(c, 2500.0);
  if (s.size() != c.x.size()) {
    std::fprintf(stderr, "fuzz_checkpoint: checkpoint_state has %zu particles, the checkpoint %zu\n", s.size(),
                 c.x.size());
    std::abort();
  }
#ifndef DEBRISBOX_FUZZ_NO_ROUND_TRIP
  if (debrisbox::encode_checkpoint(c) != bytes) {
    std::fprintf(stderr, "fuzz_checkpoint: an accepted checkpoint does not encode back to its own bytes\n");
    std::abort();
  }
#endif
  return 0;
}
