#include "bm/cli/image_io.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Building test files

// PNG chunk checksum (ISO 3309 CRC-32), for handcrafted headers that libpng
// would refuse to write.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string le32(std::uint32_t v) {
  return {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16),
          static_cast<char>(v >> 24)};
}

std::string float_bits(float f, bool little_endian) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return little_endian ? le32(bits) : be32(bits);
}

std::string be16(unsigned v) { return {static_cast<char>(v >> 8), static_cast<char>(v)}; }

const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A PNG with a valid IHDR of any size and no pixel data: enough to reach the
// size checks, which must come before any decoding.
std::string png_header_only(std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 0, 0, 0, 0};
  return kPngSignature + png_chunk("IHDR", ihdr) + png_chunk("IEND", "");
}

// A PNG written with libpng directly, for kinds write_png does not produce.
struct TestPng {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_GRAY;
  int interlace = PNG_INTERLACE_NONE;
  bool gamma_chunks = false;
  std::vector<png_byte> rows;  // packed as PNG stores them, top row first
};

[[noreturn]] void on_test_png_error(png_structp png, png_const_charp message) {
  std::fprintf(stderr, "libpng: %s\n", message);
  png_longjmp(png, 1);
}

int encode_test_png(png_structp png, png_infop info, std::FILE* file, const TestPng* spec,
                    png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return 0;
  png_init_io(png, file);
  png_set_IHDR(png, info, spec->width, spec->height, spec->bit_depth, spec->color_type,
               spec->interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (spec->color_type == PNG_COLOR_TYPE_PALETTE) {
    static const png_color kPalette[2] = {{0, 0, 0}, {255, 255, 255}};
    png_set_PLTE(png, info, kPalette, 2);
  }
  if (spec->gamma_chunks) {
    png_set_gAMA(png, info, 1.0 / 2.2);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  }
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return 1;
}

int channels(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return 4;
    default:
      return 1;
  }
}

bool write_test_png(const std::string& path, TestPng spec) {
  const std::size_t row_bytes =
      (static_cast<std::size_t>(spec.width) * channels(spec.color_type) * spec.bit_depth + 7) / 8;
  spec.rows.resize(row_bytes * spec.height);
  std::vector<png_bytep> rows(spec.height);
  for (std::size_t j = 0; j < rows.size(); ++j) rows[j] = spec.rows.data() + j * row_bytes;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return false;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, on_test_png_error, nullptr);
  png_infop info = png_create_info_struct(png);
  const int ok = encode_test_png(png, info, file, &spec, rows.data());
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0 && ok == 1;
}

// ---------------------------------------------------------------------------
// Fixture

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bm_image_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_bytes(const std::string& name, const std::string& bytes) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  static std::string read_bytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  int entries(const fs::path& dir) const {
    return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }

  // Small PNGs with varied content, so that they have a real IDAT stream to
  // damage.
  std::string gray_png_bytes() const {
    Gray8Image image(16, 16);
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) image.at(i, j) = static_cast<std::uint8_t>(i * 37 + j * 11);
    }
    const std::string p = path("source.png");
    write_png(p, image);
    const std::string bytes = read_bytes(p);
    fs::remove(p);
    return bytes;
  }
  std::string rgb_png_bytes() const {
    Rgb8Image image(16, 16);
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        image.at(i, j) = {static_cast<std::uint8_t>(i * 37), static_cast<std::uint8_t>(j * 11),
                          static_cast<std::uint8_t>(i * j)};
      }
    }
    const std::string p = path("source.png");
    write_png(p, image);
    const std::string bytes = read_bytes(p);
    fs::remove(p);
    return bytes;
  }

  fs::path dir_;
};

// The message of the FileError f throws; fails the test for anything else.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected FileError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected FileError, nothing was thrown";
  return {};
}

// Every FileError is one line that starts with the quoted path and names the
// problem.
void expect_error(const std::function<void()>& f, const std::string& path,
                  std::initializer_list<std::string> parts) {
  const std::string message = error_of(f);
  const std::string prefix = "'" + path + "': ";
  EXPECT_EQ(message.compare(0, prefix.size(), prefix), 0) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "missing '" << part << "' in: " << message;
  }
}

// ---------------------------------------------------------------------------
// Round trips and layouts

TEST_F(ImageIoTest, GrayPngRoundTripsAsHeightMap) {
  Gray8Image image(3, 2);
  const std::uint8_t values[] = {0, 128, 255, 1, 2, 254};
  for (int k = 0; k < 6; ++k) image.at(k % 3, k / 3) = values[k];
  const std::string p = path("gray.png");
  write_png(p, image);
  EXPECT_EQ(entries(dir_), 1);  // no temporary left behind

  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(map.at(k % 3, k / 3), values[k] / 255.0) << k;
}

TEST_F(ImageIoTest, RgbPngRoundTrips) {
  Rgb8Image image(2, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) {
      image.at(i, j) = {static_cast<std::uint8_t>(10 * i + j), static_cast<std::uint8_t>(100 + j),
                        static_cast<std::uint8_t>(255 - i)};
    }
  }
  const std::string p = path("normals.png");
  write_png(p, image);
  EXPECT_EQ(entries(dir_), 1);

  const Rgb8Image back = load_rgb8_png(p);
  ASSERT_EQ(back.width, 2);
  ASSERT_EQ(back.height, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(back.at(i, j).r, image.at(i, j).r);
      EXPECT_EQ(back.at(i, j).g, image.at(i, j).g);
      EXPECT_EQ(back.at(i, j).b, image.at(i, j).b);
    }
  }
}

TEST_F(ImageIoTest, WritePngReplacesAnExistingFile) {
  const std::string p = write_bytes("out.png", "old content");
  write_png(p, Gray8Image(1, 1, 7));
  EXPECT_EQ(load_height_map(p).at(0, 0), 7 / 255.0);
  EXPECT_EQ(entries(dir_), 1);
}

TEST_F(ImageIoTest, SixteenBitPngHeightMapIsScaledBy65535) {
  const unsigned values[] = {0, 1, 1000, 65535, 0x0102, 40000};
  TestPng spec;
  spec.width = 3;
  spec.height = 2;
  spec.bit_depth = 16;
  for (const unsigned v : values) {
    spec.rows.push_back(static_cast<png_byte>(v >> 8));
    spec.rows.push_back(static_cast<png_byte>(v));
  }
  const std::string p = path("h16.png");
  ASSERT_TRUE(write_test_png(p, spec));

  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(map.at(k % 3, k / 3), values[k] / 65535.0) << k;
}

TEST_F(ImageIoTest, LowBitDepthPngHeightMapIsScaledByItsMaximum) {
  TestPng spec;
  spec.width = 4;
  spec.height = 1;
  spec.bit_depth = 4;
  spec.rows = {0x0f, 0x79};  // samples 0, 15, 7, 9
  const std::string p4 = path("h4.png");
  ASSERT_TRUE(write_test_png(p4, spec));
  const golden::HeightMap map4 = load_height_map(p4);
  ASSERT_EQ(map4.width, 4);
  EXPECT_EQ(map4.at(0, 0), 0.0);
  EXPECT_EQ(map4.at(1, 0), 1.0);
  EXPECT_EQ(map4.at(2, 0), 7 / 15.0);
  EXPECT_EQ(map4.at(3, 0), 9 / 15.0);

  spec.bit_depth = 1;
  spec.width = 3;
  spec.height = 2;
  spec.rows = {0xa0, 0x40};  // rows 1 0 1 / 0 1 0
  const std::string p1 = path("h1.png");
  ASSERT_TRUE(write_test_png(p1, spec));
  const golden::HeightMap map1 = load_height_map(p1);
  ASSERT_EQ(map1.width, 3);
  ASSERT_EQ(map1.height, 2);
  const double expected[] = {1, 0, 1, 0, 1, 0};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(map1.at(k % 3, k / 3), expected[k]) << k;
}

TEST_F(ImageIoTest, InterlacedPngIsDeinterlaced) {
  TestPng spec;
  spec.width = 9;
  spec.height = 9;
  spec.interlace = PNG_INTERLACE_ADAM7;
  for (int k = 0; k < 81; ++k) spec.rows.push_back(static_cast<png_byte>(3 * k));
  const std::string p = path("adam7.png");
  ASSERT_TRUE(write_test_png(p, spec));
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 9);
  ASSERT_EQ(map.height, 9);
  for (int k = 0; k < 81; ++k) EXPECT_EQ(map.at(k % 9, k / 9), 3 * k / 255.0) << k;
}

TEST_F(ImageIoTest, GammaChunksDoNotChangeSampleValues) {
  TestPng spec;
  spec.width = 3;
  spec.height = 1;
  spec.gamma_chunks = true;
  spec.rows = {10, 128, 200};
  const std::string p = path("gamma.png");
  ASSERT_TRUE(write_test_png(p, spec));
  const golden::HeightMap map = load_height_map(p);
  EXPECT_EQ(map.at(0, 0), 10 / 255.0);
  EXPECT_EQ(map.at(1, 0), 128 / 255.0);
  EXPECT_EQ(map.at(2, 0), 200 / 255.0);

  spec.color_type = PNG_COLOR_TYPE_RGB;
  spec.width = 1;
  const std::string q = path("gamma_rgb.png");
  ASSERT_TRUE(write_test_png(q, spec));
  const Rgb8Image rgb = load_rgb8_png(q);
  EXPECT_EQ(rgb.at(0, 0).r, 10);
  EXPECT_EQ(rgb.at(0, 0).g, 128);
  EXPECT_EQ(rgb.at(0, 0).b, 200);
}

TEST_F(ImageIoTest, PlainPgm8Bit) {
  const std::string p =
      write_bytes("plain.pgm", "P2\n# made by hand\n3 2\n255\n0 128 255\n1 2 3\n");
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  const double expected[] = {0, 128, 255, 1, 2, 3};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(map.at(k % 3, k / 3), expected[k] / 255.0) << k;
}

TEST_F(ImageIoTest, PlainPgmWithNonDefaultMaxval) {
  const std::string p = write_bytes("plain1000.pgm", "P2 2 2 1000 500 1000\n0 #why not\n 1");
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 2);
  ASSERT_EQ(map.height, 2);
  EXPECT_EQ(map.at(0, 0), 0.5);
  EXPECT_EQ(map.at(1, 0), 1.0);
  EXPECT_EQ(map.at(0, 1), 0.0);
  EXPECT_EQ(map.at(1, 1), 1 / 1000.0);
}

TEST_F(ImageIoTest, RawPgm8Bit) {
  const std::string p = write_bytes(
      "raw.pgm", std::string("P5 3 2 255\n") + std::string{0, 10, '\n', ' ', '#', '\xff'});
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  // Raw bytes that look like whitespace or comments are still samples.
  const double expected[] = {0, 10, '\n', ' ', '#', 255};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(map.at(k % 3, k / 3), expected[k] / 255.0) << k;
}

// The reader's buffer is sized by the file (one byte over, up to 64 KiB): a
// file past that is read through several buffer fills, every sample intact.
TEST_F(ImageIoTest, RawPgmLongerThanTheReadBufferIsReadWhole) {
  const int width = 300;
  const int height = 300;
  std::string bytes = "P5\n300 300\n255\n";
  const int header = static_cast<int>(bytes.size());
  for (int k = 0; k < width * height; ++k) bytes += static_cast<char>((k * 7) % 251);
  ASSERT_GT(bytes.size(), 65536u);
  const golden::HeightMap map = load_height_map(write_bytes("long.pgm", bytes));
  ASSERT_EQ(map.width, width);
  ASSERT_EQ(map.height, height);
  // The samples on either side of the first fill's end (file byte 65536).
  const int boundary = 65536 - header;
  for (const int k : {0, boundary - 1, boundary, boundary + 1, width * height - 1}) {
    EXPECT_EQ(map.at(k % width, k / width), ((k * 7) % 251) / 255.0) << k;
  }
}

// A file whose size fstat cannot give (a pipe, such as a shell's <(...)) is
// read through the 64 KiB buffer until its end.
TEST_F(ImageIoTest, PgmFromANamedPipe) {
  const std::string fifo = path("pipe.pgm");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::string bytes = "P5\n2 1\n255\n";
  bytes += std::string{10, static_cast<char>(200)};
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << bytes; });
  std::optional<golden::HeightMap> map;
  std::string error;
  try {
    map = load_height_map(fifo);
  } catch (const FileError& e) {
    error = e.what();
  }
  // Had the reader not opened the pipe, the writer would still wait in open:
  // a reader that opens without blocking releases it.
  const int release = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  writer.join();
  if (release >= 0) ::close(release);
  ASSERT_TRUE(map.has_value()) << error;
  ASSERT_EQ(map->width, 2);
  ASSERT_EQ(map->height, 1);
  EXPECT_EQ(map->at(0, 0), 10 / 255.0);
  EXPECT_EQ(map->at(1, 0), 200 / 255.0);
}

TEST_F(ImageIoTest, RawPgmWithSmallMaxvalUsesOneBytePerSample) {
  const std::string p = write_bytes("raw100.pgm", "P5\n2 1\n100\n" + std::string{50, 100});
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 2);
  EXPECT_EQ(map.at(0, 0), 0.5);
  EXPECT_EQ(map.at(1, 0), 1.0);
}

TEST_F(ImageIoTest, RawPgm16BitIsBigEndian) {
  const unsigned values[] = {258, 1, 999, 1000};  // 258 would read as 513 little-endian
  std::string bytes = "P5\n2 2\n1000\n";
  for (const unsigned v : values) bytes += be16(v);
  const std::string p = write_bytes("raw16.pgm", bytes);
  const golden::HeightMap map = load_height_map(p);
  ASSERT_EQ(map.width, 2);
  ASSERT_EQ(map.height, 2);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(map.at(k % 2, k / 2), values[k] / 1000.0) << k;
}

TEST_F(ImageIoTest, PfmRoundTripIsBitExact) {
  golden::Image image(3, 2);
  const double values[] = {0.0,
                           -1.5,
                           static_cast<double>(0.1f),
                           static_cast<double>(1e-30f),
                           static_cast<double>(std::numeric_limits<float>::max()),
                           -0.0};
  for (int k = 0; k < 6; ++k) image.at(k % 3, k / 3) = values[k];
  const std::string p = path("out.pfm");
  write_pfm(p, image);
  EXPECT_EQ(entries(dir_), 1);

  const golden::Image back = read_pfm(p);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(back.at(k % 3, k / 3), values[k]) << k;
    EXPECT_EQ(std::signbit(back.at(k % 3, k / 3)), std::signbit(values[k])) << k;
  }
}

TEST_F(ImageIoTest, PfmRoundsDoublesToFloat) {
  const std::string p = path("round.pfm");
  write_pfm(p, golden::Image(1, 1, 0.1));
  EXPECT_EQ(read_pfm(p).at(0, 0), static_cast<double>(0.1f));
}

TEST_F(ImageIoTest, PfmIsWrittenBottomRowFirstLittleEndian) {
  golden::Image image(1, 2);
  image.at(0, 0) = 1.0;  // top
  image.at(0, 1) = 2.0;  // bottom
  const std::string p = path("layout.pfm");
  write_pfm(p, image);
  const std::string expected =
      std::string("Pf\n1 2\n-1.0\n") + float_bits(2.0f, true) + float_bits(1.0f, true);
  EXPECT_EQ(read_bytes(p), expected);
}

TEST_F(ImageIoTest, ReadsBigEndianPfm) {
  const std::string p =
      write_bytes("be.pfm", "Pf\n2 2\n1.0\n" + float_bits(1.0f, false) + float_bits(-2.0f, false) +
                                float_bits(0.25f, false) + float_bits(8.0f, false));
  const golden::Image image = read_pfm(p);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.at(0, 1), 1.0);  // first in the file: bottom row
  EXPECT_EQ(image.at(1, 1), -2.0);
  EXPECT_EQ(image.at(0, 0), 0.25);
  EXPECT_EQ(image.at(1, 0), 8.0);
}

TEST_F(ImageIoTest, ReadsLittleEndianPfmWithAnyNegativeScale) {
  const std::string p =
      write_bytes("le.pfm", "Pf 2 1 -0.5\n" + float_bits(3.0f, true) + float_bits(-4.0f, true));
  const golden::Image image = read_pfm(p);
  ASSERT_EQ(image.width, 2);
  EXPECT_EQ(image.at(0, 0), 3.0);
  EXPECT_EQ(image.at(1, 0), -4.0);
}

TEST_F(ImageIoTest, FormatIsDetectedByContentNotExtension) {
  const std::string p = path("really_a_png.pgm");
  write_png(p, Gray8Image(1, 1, 51));
  EXPECT_EQ(load_height_map(p).at(0, 0), 51 / 255.0);
  const std::string q = write_bytes("really_a_pgm.png", "P2 1 1 255 102");
  EXPECT_EQ(load_height_map(q).at(0, 0), 102 / 255.0);
}

// ---------------------------------------------------------------------------
// Read errors

TEST_F(ImageIoTest, MissingFile) {
  const std::string p = path("maps/x.png");
  expect_error([&] { load_height_map(p); }, p, {"cannot open: No such file or directory"});
  expect_error([&] { load_rgb8_png(p); }, p, {"cannot open: No such file or directory"});
  expect_error([&] { read_pfm(p); }, p, {"cannot open: No such file or directory"});
}

TEST_F(ImageIoTest, DirectoryIsNotReadable) {
  const std::string p = dir_.string();
  expect_error([&] { load_height_map(p); }, p, {"cannot read: Is a directory"});
  expect_error([&] { read_pfm(p); }, p, {"cannot read"});
}

TEST_F(ImageIoTest, EmptyFile) {
  const std::string p = write_bytes("empty.png", "");
  expect_error([&] { load_height_map(p); }, p, {"file is empty"});
  expect_error([&] { load_rgb8_png(p); }, p, {"file is empty"});
  expect_error([&] { read_pfm(p); }, p, {"file is empty"});
}

TEST_F(ImageIoTest, UnknownMagic) {
  for (const std::string& bytes : {std::string("GIF89a\1\0\1\0"), std::string("P6\n1 1\n255\nabc"),
                                   std::string("P"), std::string("P5x"), std::string("\x89PN")}) {
    const std::string p = write_bytes("x.png", bytes);
    expect_error([&] { load_height_map(p); }, p, {"not a PNG, PGM or PFM file"});
    expect_error([&] { load_rgb8_png(p); }, p, {"not a PNG, PGM or PFM file"});
    expect_error([&] { read_pfm(p); }, p, {"not a PNG, PGM or PFM file"});
  }
}

TEST_F(ImageIoTest, KnownFormatGivenToTheWrongReader) {
  const std::string pfm = write_bytes("x.pfm", "Pf\n1 1\n-1.0\n" + float_bits(1.0f, true));
  expect_error([&] { load_height_map(pfm); }, pfm, {"height map must be a PNG or PGM file", "PFM"});
  expect_error([&] { load_rgb8_png(pfm); }, pfm, {"expected an 8-bit RGB PNG", "PFM"});
  const std::string pgm = write_bytes("x.pgm", "P2 1 1 255 0");
  expect_error([&] { load_rgb8_png(pgm); }, pgm, {"expected an 8-bit RGB PNG, got a PGM file"});
  expect_error([&] { read_pfm(pgm); }, pgm, {"expected a PFM file, got a PGM file"});
  const std::string png = path("x.png");
  write_png(png, Gray8Image(1, 1));
  expect_error([&] { read_pfm(png); }, png, {"expected a PFM file, got a PNG file"});
}

TEST_F(ImageIoTest, TruncatedPng) {
  const std::string gray = gray_png_bytes();
  const std::string rgb = rgb_png_bytes();
  for (const std::size_t size :
       {std::size_t{5}, std::size_t{8}, std::size_t{20}, std::size_t{33}, std::size_t{60}}) {
    const std::string p = write_bytes("cut.png", gray.substr(0, size));
    expect_error([&] { load_height_map(p); }, p, {"truncated or corrupt PNG data ("});
    const std::string q = write_bytes("cut_rgb.png", rgb.substr(0, size));
    expect_error([&] { load_rgb8_png(q); }, q, {"truncated or corrupt PNG data ("});
  }
  // Cut inside the pixel data, and just before the end (the IEND chunk).
  for (const std::size_t size : {gray.size() / 2, gray.size() - 1}) {
    const std::string p = write_bytes("cut.png", gray.substr(0, size));
    expect_error([&] { load_height_map(p); }, p,
                 {"truncated or corrupt PNG data (unexpected end of file"});
  }
  for (const std::size_t size : {rgb.size() / 2, rgb.size() - 1}) {
    const std::string q = write_bytes("cut_rgb.png", rgb.substr(0, size));
    expect_error([&] { load_rgb8_png(q); }, q,
                 {"truncated or corrupt PNG data (unexpected end of file"});
  }
}

// The CRC sits after the chunk data, so damage it directly: damaged data would
// fail in zlib first.
TEST_F(ImageIoTest, CorruptPngCrc) {
  std::string bytes = gray_png_bytes();
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const std::size_t length = (std::size_t{static_cast<unsigned char>(bytes[idat - 4])} << 24) |
                             (std::size_t{static_cast<unsigned char>(bytes[idat - 3])} << 16) |
                             (std::size_t{static_cast<unsigned char>(bytes[idat - 2])} << 8) |
                             std::size_t{static_cast<unsigned char>(bytes[idat - 1])};
  const std::size_t crc = idat + 4 + length;
  ASSERT_LT(crc + 4, bytes.size());
  bytes[crc] = static_cast<char>(bytes[crc] ^ 0x55);
  const std::string p = write_bytes("crc.png", bytes);
  expect_error([&] { load_height_map(p); }, p, {"truncated or corrupt PNG data (", "CRC"});
}

TEST_F(ImageIoTest, CorruptPngPixelData) {
  std::string bytes = rgb_png_bytes();
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  bytes[idat + 4] = static_cast<char>(bytes[idat + 4] ^ 0x55);  // the zlib header
  const std::string p = write_bytes("data.png", bytes);
  expect_error([&] { load_rgb8_png(p); }, p, {"truncated or corrupt PNG data ("});
}

TEST_F(ImageIoTest, CorruptIhdrCrc) {
  std::string bytes = gray_png_bytes();
  bytes[29] = static_cast<char>(bytes[29] ^ 1);  // last byte of the IHDR CRC
  const std::string p = write_bytes("ihdr.png", bytes);
  expect_error([&] { load_height_map(p); }, p, {"truncated or corrupt PNG data (", "CRC"});
}

TEST_F(ImageIoTest, GarbageAfterPngHeader) {
  const std::string bytes = gray_png_bytes();
  std::string garbage;
  for (int k = 0; k < 200; ++k) garbage += static_cast<char>((k * 97 + 13) & 0xff);
  const std::string p = write_bytes("garbage.png", bytes.substr(0, 33) + garbage);
  expect_error([&] { load_height_map(p); }, p, {"truncated or corrupt PNG data ("});
  expect_error([&] { load_rgb8_png(p); }, p, {"truncated or corrupt PNG data ("});
}

TEST_F(ImageIoTest, NonGrayPngAsHeightMap) {
  const std::string rgb = path("rgb.png");
  write_png(rgb, Rgb8Image(2, 2));
  expect_error([&] { load_height_map(rgb); }, rgb,
               {"height map must be a grayscale image, got RGB"});

  const std::pair<int, const char*> kinds[] = {
      {PNG_COLOR_TYPE_RGB_ALPHA, "got RGBA"},
      {PNG_COLOR_TYPE_GRAY_ALPHA, "got grayscale with alpha"},
      {PNG_COLOR_TYPE_PALETTE, "got palette"}};
  for (const auto& [color_type, words] : kinds) {
    TestPng spec;
    spec.width = 2;
    spec.height = 2;
    spec.color_type = color_type;
    const std::string p = path("kind.png");
    ASSERT_TRUE(write_test_png(p, spec));
    expect_error([&] { load_height_map(p); }, p, {"height map must be a grayscale image", words});
  }
}

TEST_F(ImageIoTest, NonRgb8PngAsNormalMap) {
  const std::string gray = path("gray.png");
  write_png(gray, Gray8Image(2, 2));
  expect_error([&] { load_rgb8_png(gray); }, gray,
               {"expected an 8-bit RGB PNG, got 8-bit grayscale"});

  struct Kind {
    int color_type;
    int bit_depth;
    const char* words;
  };
  const Kind kinds[] = {{PNG_COLOR_TYPE_RGB, 16, "got 16-bit RGB"},
                        {PNG_COLOR_TYPE_RGB_ALPHA, 8, "got 8-bit RGBA"},
                        {PNG_COLOR_TYPE_GRAY, 16, "got 16-bit grayscale"},
                        {PNG_COLOR_TYPE_GRAY_ALPHA, 8, "got 8-bit grayscale with alpha"},
                        {PNG_COLOR_TYPE_PALETTE, 8, "got 8-bit palette"}};
  for (const Kind& kind : kinds) {
    TestPng spec;
    spec.width = 2;
    spec.height = 2;
    spec.color_type = kind.color_type;
    spec.bit_depth = kind.bit_depth;
    const std::string p = path("kind.png");
    ASSERT_TRUE(write_test_png(p, spec));
    expect_error([&] { load_rgb8_png(p); }, p, {"expected an 8-bit RGB PNG", kind.words});
  }
}

TEST_F(ImageIoTest, PngLargerThanTheLimit) {
  const std::string p = write_bytes("big.png", png_header_only(10000, 20));
  expect_error([&] { load_height_map(p); }, p,
               {"image is 10000x20 pixels, larger than the 8192x8192 limit"});
  const std::string q = write_bytes("tall.png", png_header_only(20, 8193));
  expect_error([&] { load_rgb8_png(q); }, q, {"image is 20x8193 pixels, larger than the"});
  // Beyond what PNG allows at all: still the size message, not an overflow.
  const std::string r = write_bytes("huge.png", png_header_only(0xffffffffu, 1));
  expect_error([&] { load_height_map(r); }, r, {"image is 4294967295x1 pixels"});
}

TEST_F(ImageIoTest, PngOfZeroSize) {
  const std::string p = write_bytes("zero.png", png_header_only(0, 5));
  expect_error([&] { load_height_map(p); }, p, {"zero width or height (0x5 pixels)"});
  expect_error([&] { load_rgb8_png(p); }, p, {"zero width or height"});
}

TEST_F(ImageIoTest, PgmLargerThanTheLimit) {
  const std::string p = write_bytes("big.pgm", "P5\n10000 20\n255\n");
  expect_error([&] { load_height_map(p); }, p,
               {"image is 10000x20 pixels, larger than the 8192x8192 limit"});
  const std::string q = write_bytes("huge.pgm", "P2 1 099999999999999999999999999 255\n");
  expect_error([&] { load_height_map(q); }, q,
               {"image is 1x99999999999999999999999999 pixels, larger than"});
}

TEST_F(ImageIoTest, PgmOfZeroSize) {
  const std::string p = write_bytes("zero.pgm", "P2\n0 5\n255\n");
  expect_error([&] { load_height_map(p); }, p, {"zero width or height (0x5 pixels)"});
}

TEST_F(ImageIoTest, TruncatedRawPgm) {
  const std::string p = write_bytes("cut.pgm", "P5\n4 4\n255\n" + std::string(10, 'x'));
  expect_error([&] { load_height_map(p); }, p,
               {"truncated PGM data (expected 16 samples, got 10)"});
  const std::string q = write_bytes("cut16.pgm", "P5 2 2 1000\n" + std::string(5, 1));
  expect_error([&] { load_height_map(q); }, q, {"truncated PGM data (expected 4 samples, got 2)"});
  const std::string r = write_bytes("nodata.pgm", "P5 2 2 255\n");
  expect_error([&] { load_height_map(r); }, r, {"truncated PGM data (expected 4 samples, got 0)"});
}

TEST_F(ImageIoTest, TruncatedPlainPgm) {
  const std::string p = write_bytes("cut.pgm", "P2 2 2 255 1 2 3\n");
  expect_error([&] { load_height_map(p); }, p, {"truncated PGM data (expected 4 samples, got 3)"});
}

TEST_F(ImageIoTest, TruncatedPgmHeader) {
  const std::string p = write_bytes("cut.pgm", "P5\n3");
  expect_error([&] { load_height_map(p); }, p, {"truncated PGM header (missing height)"});
  const std::string q = write_bytes("cut2.pgm", "P2 3 2 # no maxval\n");
  expect_error([&] { load_height_map(q); }, q, {"truncated PGM header (missing maxval)"});
}

TEST_F(ImageIoTest, PgmSampleAboveMaxval) {
  const std::string p = write_bytes("plain.pgm", "P2 2 1 255 0 300");
  expect_error([&] { load_height_map(p); }, p, {"sample 300 exceeds maxval 255", "(1, 0)"});
  const std::string q = write_bytes("raw16.pgm", "P5 1 2 1000\n" + be16(1000) + be16(1001));
  expect_error([&] { load_height_map(q); }, q, {"sample 1001 exceeds maxval 1000", "(0, 1)"});
  const std::string r = write_bytes("raw8.pgm", "P5 1 1 100\n" + std::string(1, '\xc8'));
  expect_error([&] { load_height_map(r); }, r, {"sample 200 exceeds maxval 100"});
}

TEST_F(ImageIoTest, PgmHeaderWithBadFields) {
  const std::pair<const char*, const char*> cases[] = {
      {"P2\nabc 2\n255\n", "invalid PGM header: width is not a number (got 'abc')"},
      {"P2 3 2x 255\n", "invalid PGM header: height is not a number (got '2x')"},
      {"P2 3 -2 255\n", "height is not a number"},
      {"P5 3 2 2.5\n", "invalid PGM header: maxval is not a number (got '2.5')"},
      {"P5 3 2 0\n", "invalid PGM header: maxval 0 is outside 1..65535"},
      {"P5 3 2 70000\n", "maxval 70000 is outside 1..65535"},
  };
  for (const auto& [bytes, words] : cases) {
    const std::string p = write_bytes("bad.pgm", bytes);
    expect_error([&] { load_height_map(p); }, p, {words});
  }
}

TEST_F(ImageIoTest, PlainPgmWithNonNumericSample) {
  const std::string p = write_bytes("bad.pgm", "P2 2 1 255 1 x7");
  expect_error([&] { load_height_map(p); }, p,
               {"invalid PGM data: sample at (1, 0) is not a number (got 'x7')"});
}

TEST_F(ImageIoTest, PfmWithNonFiniteSample) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::string p =
      write_bytes("nan.pfm", "Pf\n2 1\n-1.0\n" + float_bits(1.0f, true) + float_bits(nan, true));
  expect_error([&] { read_pfm(p); }, p, {"sample at (1, 0) is not finite"});
  // The first row in the file is the bottom one, row 1 of a 2-row grid.
  const std::string q =
      write_bytes("inf.pfm", "Pf\n1 2\n1.0\n" + float_bits(-inf, false) + float_bits(1.0f, false));
  expect_error([&] { read_pfm(q); }, q, {"sample at (0, 1) is not finite"});
}

TEST_F(ImageIoTest, ColourPfmIsRejected) {
  const std::string p = write_bytes("colour.pfm", "PF\n1 1\n-1.0\n" + std::string(12, '\0'));
  expect_error([&] { read_pfm(p); }, p, {"colour PFM (PF) is not supported"});
}

TEST_F(ImageIoTest, PfmHeaderWithBadFields) {
  const std::pair<const char*, const char*> cases[] = {
      {"Pf\n1 1\n0\n", "invalid PFM header: scale must be a nonzero finite number (got '0')"},
      {"Pf\n1 1\nabc\n", "scale must be a nonzero finite number (got 'abc')"},
      {"Pf\n1 1\nnan\n", "scale must be a nonzero finite number"},
      {"Pf\n1 1\n-1.0x\n", "scale must be a nonzero finite number"},
      {"Pf\n1 1\n", "truncated PFM header (missing scale)"},
      {"Pf\nw 1\n-1\n", "invalid PFM header: width is not a number (got 'w')"},
      {"Pf\n0 1\n-1\n", "zero width or height (0x1 pixels)"},
      {"Pf\n1 9000\n-1\n", "image is 1x9000 pixels, larger than the 8192x8192 limit"},
  };
  for (const auto& [bytes, words] : cases) {
    const std::string p = write_bytes("bad.pfm", bytes);
    expect_error([&] { read_pfm(p); }, p, {words});
  }
}

TEST_F(ImageIoTest, TruncatedPfm) {
  const std::string p = write_bytes("cut.pfm", "Pf 2 2 -1.0\n" + std::string(9, '\0'));
  expect_error([&] { read_pfm(p); }, p, {"truncated PFM data (expected 4 samples, got 2)"});
}

// ---------------------------------------------------------------------------
// Write errors

TEST_F(ImageIoTest, WritersRejectEmptyImages) {
  const std::string p = path("empty.png");
  expect_error([&] { write_png(p, Gray8Image{}); }, p, {"zero width or height (0x0 pixels)"});
  expect_error([&] { write_png(p, Rgb8Image(0, 3)); }, p, {"zero width or height (0x3 pixels)"});
  const std::string q = path("empty.pfm");
  expect_error([&] { write_pfm(q, golden::Image{}); }, q, {"zero width or height"});
  EXPECT_EQ(entries(dir_), 0);
}

TEST_F(ImageIoTest, WritersRejectImagesBeyondTheLimit) {
  const std::string p = path("big.png");
  expect_error([&] { write_png(p, Gray8Image(8193, 1)); }, p,
               {"image is 8193x1 pixels, larger than the 8192x8192 limit"});
  expect_error([&] { write_png(p, Rgb8Image(1, 8193)); }, p, {"image is 1x8193 pixels"});
  const std::string q = path("big.pfm");
  expect_error([&] { write_pfm(q, golden::Image(8193, 2)); }, q, {"image is 8193x2 pixels"});
  EXPECT_EQ(entries(dir_), 0);
}

TEST_F(ImageIoTest, WritersRejectGridsWithInconsistentData) {
  Gray8Image image(2, 2);
  image.data.resize(3);
  const std::string p = path("bad.png");
  expect_error([&] { write_png(p, image); }, p, {"image data holds 3 samples, expected 4"});
  EXPECT_EQ(entries(dir_), 0);
}

TEST_F(ImageIoTest, WritePfmRejectsNonFiniteAndOutOfRangeSamples) {
  const std::string p = write_bytes("out.pfm", "old");
  golden::Image image(3, 2, 0.5);
  image.at(1, 0) = std::nan("");
  expect_error([&] { write_pfm(p, image); }, p, {"sample at (1, 0) is not finite"});
  image.at(1, 0) = 0.0;
  image.at(2, 1) = -std::numeric_limits<double>::infinity();
  expect_error([&] { write_pfm(p, image); }, p, {"sample at (2, 1) is not finite"});
  image.at(2, 1) = 1e300;
  expect_error([&] { write_pfm(p, image); }, p,
               {"sample at (2, 1) is outside the 32-bit float range"});
  // The old file survives and nothing else appears.
  EXPECT_EQ(read_bytes(p), "old");
  EXPECT_EQ(entries(dir_), 1);
}

TEST_F(ImageIoTest, WriteIntoMissingDirectoryLeavesNothing) {
  const std::string png = path("missing/out.png");
  const std::string pfm = path("missing/out.pfm");
  expect_error([&] { write_png(png, Gray8Image(2, 2)); }, png,
               {"cannot write: No such file or directory"});
  expect_error([&] { write_png(png, Rgb8Image(2, 2)); }, png,
               {"cannot write: No such file or directory"});
  expect_error([&] { write_pfm(pfm, golden::Image(2, 2)); }, pfm,
               {"cannot write: No such file or directory"});
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_EQ(entries(dir_), 0);
}

TEST_F(ImageIoTest, WriteOverADirectoryFailsAndLeavesNoTemporary) {
  const std::string target = path("taken");
  fs::create_directories(target);
  expect_error([&] { write_png(target, Gray8Image(2, 2)); }, target, {"cannot write: "});
  expect_error([&] { write_pfm(target, golden::Image(2, 2)); }, target, {"cannot write: "});
  EXPECT_EQ(entries(dir_), 1);
  EXPECT_EQ(entries(target), 0);
}

}  // namespace
}  // namespace bm::cli

namespace bm::cli {
namespace {

// zlib's stored (uncompressed) form of `raw`: header, one final stored block,
// Adler-32. Enough for hand-made image data.
std::string zlib_stored(const std::string& raw) {
  std::uint32_t a = 1, b = 0;
  for (char c : raw) {
    a = (a + static_cast<unsigned char>(c)) % 65521;
    b = (b + a) % 65521;
  }
  const auto n = static_cast<unsigned>(raw.size());
  return std::string{0x78, 0x01, 0x01} + static_cast<char>(n & 0xff) + static_cast<char>(n >> 8) +
         static_cast<char>(~n & 0xff) + static_cast<char>((~n >> 8) & 0xff) + raw +
         be32((b << 16) | a);
}

TEST_F(ImageIoTest, APngWithMoreRowsThanItsHeaderIsRefused) {
  const std::string ihdr = be32(4) + be32(2) + std::string{8, 0, 0, 0, 0};
  const auto image = [&](int rows) {
    std::string raw;
    for (int r = 0; r < rows; ++r)
      raw += std::string(1, '\0') + std::string(4, static_cast<char>(40 * r));
    return kPngSignature + png_chunk("IHDR", ihdr) + png_chunk("IDAT", zlib_stored(raw)) +
           png_chunk("IEND", "");
  };
  const std::string ok = write_bytes("two.png", image(2));
  EXPECT_EQ(load_height_map(ok).at(0, 1), 40 / 255.0);
  const std::string p = write_bytes("six.png", image(6));
  expect_error([&] { load_height_map(p); }, p, {"more image data than its header's 4x2 pixels"});
}

TEST_F(ImageIoTest, AChunkLongerThanTheFileIsRefusedBeforeItIsRead) {
  const std::string ihdr = be32(4) + be32(2) + std::string{8, 0, 0, 0, 0};
  const std::string p = write_bytes(
      "text.png", kPngSignature + png_chunk("IHDR", ihdr) + be32(0x7fffffff) + "tEXtabc");
  expect_error([&] { load_height_map(p); }, p, {"chunk 'tEXt' at byte 33 claims 2147483647 bytes"});
}

}  // namespace
}  // namespace bm::cli
