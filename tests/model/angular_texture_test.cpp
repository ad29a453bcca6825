#include "bm/model/angular_texture.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/model/host_interface.hpp"

namespace bm::model {
namespace {

TEST(AngularTexture, AWordIsThetaAbovePhiLittleEndian) {
  Params p;
  p.host.texel_theta_bits = 10;
  p.host.texel_phi_bits = 10;
  const TexelWordFormat f = texel_word_format(p);
  EXPECT_EQ(f.bytes, 4);  // 20 bits, rounded up to a power of two of bytes
  AngularTexture t(3, 2, f);
  EXPECT_EQ(t.byte_count(), 24u);
  // theta 5, phi -1: 5 << 10 | 0x3ff = 0x17ff.
  t.set(1, 1, {5, -1});
  const unsigned char* b = t.bytes() + 4 * 4;  // texel (1, 1) is the fifth
  EXPECT_EQ(b[0], 0xff);
  EXPECT_EQ(b[1], 0x17);
  EXPECT_EQ(b[2], 0x00);
  EXPECT_EQ(b[3], 0x00);
  EXPECT_EQ(t.at(1, 1).theta, 5);
  EXPECT_EQ(t.at(1, 1).phi, -1);
  EXPECT_EQ(t.at(0, 1).theta, 0);  // untouched neighbours stay (0, 0)
  EXPECT_EQ(t.at(2, 1).phi, 0);
}

TEST(AngularTexture, NarrowWordsTakeOneOrTwoBytes) {
  Params p;
  p.host.texel_theta_bits = 4;
  p.host.texel_phi_bits = 4;
  EXPECT_EQ(texel_word_format(p).bytes, 1);
  p.host.texel_theta_bits = 7;
  p.host.texel_phi_bits = 9;
  const TexelWordFormat f = texel_word_format(p);
  EXPECT_EQ(f.bytes, 2);
  AngularTexture t(2, 1, f);
  // theta 127, phi -256 (the most negative 9-bit angle): 127 << 9 | 0x100.
  t.set(1, 0, {127, -256});
  EXPECT_EQ(t.bytes()[2], 0x00);
  EXPECT_EQ(t.bytes()[3], 0xff);
  EXPECT_EQ(t.at(1, 0).theta, 127);
  EXPECT_EQ(t.at(1, 0).phi, -256);
}

TEST(AngularTexture, EveryCodeSurvivesItsWord) {
  Params p;
  p.host.texel_theta_bits = 6;
  p.host.texel_phi_bits = 5;
  const TexelWordFormat f = texel_word_format(p);
  for (std::int64_t theta = 0; theta < 64; ++theta) {
    for (std::int64_t phi = -16; phi < 16; ++phi) {
      const Texel back = unpack_texel(pack_texel({theta, phi}, f), f);
      ASSERT_EQ(back.theta, theta);
      ASSERT_EQ(back.phi, phi);
    }
  }
}

TEST(QuantizeTexture, FromRowsEqualsFromTheWholeMap) {
  // 150 rows: three of the row-source's blocks, the last one short.
  const Params p;
  const golden::HeightGradientSource rows(golden::builtin_height_rows("bricks", 48, 150),
                                          golden::Filter::kSobel, golden::Edge::kWrap, 4.0);
  const AngularTexture streamed = quantize_texture(rows, p);
  const AngularTexture whole = quantize_texture(golden::gradient_map(rows), p);
  ASSERT_EQ(streamed.width, 48);
  ASSERT_EQ(streamed.height, 150);
  ASSERT_EQ(streamed.byte_count(), whole.byte_count());
  int relief = 0;
  for (int j = 0; j < 150; ++j) {
    for (int i = 0; i < 48; ++i) {
      ASSERT_EQ(streamed.at(i, j).theta, whole.at(i, j).theta) << i << "," << j;
      ASSERT_EQ(streamed.at(i, j).phi, whole.at(i, j).phi) << i << "," << j;
      relief += whole.at(i, j).theta != 0;
    }
  }
  EXPECT_GT(relief, 0);  // the bevels tilt
}

TEST(QuantizeTexture, EachTexelIsItsNormalsCode) {
  const Params p;
  golden::GradientMap g(2, 1);
  g.at(0, 0) = {0.0, 0.0};
  g.at(1, 0) = {-1.0, 0.0};  // n' = (1, 0, 1) / sqrt(2): theta pi/4, phi 0
  const AngularTexture t = quantize_texture(g, p);
  EXPECT_EQ(t.at(0, 0).theta, 0);
  EXPECT_EQ(t.at(1, 0).theta, 512);  // pi/4 of [0, pi/2) in 10 bits
  EXPECT_EQ(t.at(1, 0).phi, 0);
}

}  // namespace
}  // namespace bm::model
