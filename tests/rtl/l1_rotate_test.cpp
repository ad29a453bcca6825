// L1 (bm_l1_rotate) against bm::model::rotate_into_frame, bit for bit: the
// six rotated vectors of a triangle and the per-vertex saturation flags, for
// identity and axis-permuting frames, full-scale and saturating inputs,
// rounding ties, random frames and vectors, and random stalls on both streams
// (the cases of l1_rotate_cases.hpp, which bm_l1_rotate_shared passes too).
#include <gtest/gtest.h>

#include "Vbm_l1_rotate.h"
#include "l1_rotate_cases.hpp"

namespace bm::rtl_test {
namespace {

// bm_l1_rotate's Latency; a triangle every cycle.
using L1Unit = L1RotateUnit<Vbm_l1_rotate, 2, 1>;

TEST(RtlL1Rotate, DirectedFramesExtremesAndTiesBitExact) {
  directed_frames_extremes_and_ties_bit_exact<L1Unit>(seed(41));
}

TEST(RtlL1Rotate, IdentityFramePassesTheVectorThrough) {
  identity_frame_passes_the_vector_through<L1Unit>(seed(42));
}

TEST(RtlL1Rotate, RandomFramesAndVectorsBitExact) {
  random_frames_and_vectors_bit_exact<L1Unit>(seed(43), seed(44));
}

TEST(RtlL1Rotate, RandomStallsKeepEveryTriangleInOrder) {
  random_stalls_keep_every_triangle_in_order<L1Unit>(seed(45), seed(46));
}

TEST(RtlL1Rotate, AssertionCatchesInputChangedWhileStalled) {
  assertion_catches_input_changed_while_stalled<L1Unit>(seed(47));
}

}  // namespace
}  // namespace bm::rtl_test
