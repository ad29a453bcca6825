#include "bm/cli/image_io.hpp"

#include <png.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "bm/cli/atomic_file.hpp"

namespace bm::cli {
namespace {

// ---------------------------------------------------------------------------
// Messages

// Control characters would break the one-line promise of FileError.
std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? '?' : c;
  }
  return out;
}

std::string quote(const std::string& path) { return "'" + printable(path) + "'"; }

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw FileError(quote(path) + ": " + problem);
}

[[noreturn]] void fail_errno(const std::string& path, const char* action, int err) {
  fail(path, std::string(action) + ": " + std::strerror(err));
}

std::string position(std::uint64_t i, std::uint64_t j) {
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

// Takes 64-bit sizes so that header values are checked before they are
// narrowed to int.
void check_dimensions(const std::string& path, const std::string& width, const std::string& height,
                      bool zero, bool too_large) {
  const std::string size = width + "x" + height + " pixels";
  if (zero) fail(path, "image has zero width or height (" + size + ")");
  if (too_large) {
    const std::string limit = std::to_string(kMaxImageDimension);
    fail(path, "image is " + size + ", larger than the " + limit + "x" + limit + " limit");
  }
}

void check_dimensions(const std::string& path, std::uint64_t width, std::uint64_t height) {
  const auto max = static_cast<std::uint64_t>(kMaxImageDimension);
  check_dimensions(path, std::to_string(width), std::to_string(height), width == 0 || height == 0,
                   width > max || height > max);
}

// Grid's fields are public, so a caller may have resized data behind its back;
// writing such a grid would read out of bounds.
template <typename T>
void check_writable(const std::string& path, const golden::Grid<T>& image) {
  if (image.width < 0 || image.height < 0) {
    fail(path, "image has negative size (" + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " pixels)");
  }
  check_dimensions(path, static_cast<std::uint64_t>(image.width),
                   static_cast<std::uint64_t>(image.height));
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.data.size() != expected) {
    fail(path, "image data holds " + std::to_string(image.data.size()) + " samples, expected " +
                   std::to_string(expected));
  }
}

// ---------------------------------------------------------------------------
// Input

constexpr std::size_t kHeadSize = 24;  // PNG signature + IHDR length, type, width, height

// A buffered reader that never throws once open, so that libpng callbacks can
// use it. It keeps the first bytes for format detection and reports read
// errors through error() rather than mixing them up with end of file.
class InputFile {
 public:
  explicit InputFile(const std::string& path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (file_ == nullptr) fail_errno(path, "cannot open", errno);
    buffer_.resize(buffer_size(file_));
    fill();
    head_size_ = end_ < kHeadSize ? end_ : kHeadSize;
    std::memcpy(head_.data(), buffer_.data(), head_size_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() { std::fclose(file_); }

  const unsigned char* head() const { return head_.data(); }
  std::size_t head_size() const { return head_size_; }
  int error() const { return error_; }

  int get() {
    if (pos_ == end_ && !fill()) return EOF;
    return buffer_[pos_++];
  }

  std::size_t read(unsigned char* out, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
      if (pos_ == end_ && !fill()) break;
      const std::size_t n = std::min(size - done, end_ - pos_);
      std::memcpy(out + done, buffer_.data() + pos_, n);
      pos_ += n;
      done += n;
    }
    return done;
  }

 private:
  // A regular file smaller than the usual buffer gets one byte more than its
  // size, so the first read finds the end, but never less than a page, so that
  // the head is whole even where the size is wrong (files in /proc say 0);
  // anything else (a pipe) reads through the usual buffer.
  static std::size_t buffer_size(std::FILE* file) {
    constexpr std::size_t kBufferSize = std::size_t{1} << 16;
    constexpr std::size_t kMinBufferSize = 4096;
    static_assert(kMinBufferSize >= kHeadSize);
    struct stat st {};
    if (::fstat(::fileno(file), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size < 0) {
      return kBufferSize;
    }
    return std::clamp(static_cast<std::size_t>(st.st_size) + 1, kMinBufferSize, kBufferSize);
  }

  bool fill() {
    if (at_end_) return false;
    errno = 0;
    pos_ = 0;
    end_ = std::fread(buffer_.data(), 1, buffer_.size(), file_);
    if (end_ < buffer_.size()) {
      at_end_ = true;
      if (std::ferror(file_) != 0) error_ = errno != 0 ? errno : EIO;
    }
    return end_ > 0;
  }

  std::FILE* file_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  bool at_end_ = false;
  int error_ = 0;
  std::array<unsigned char, kHeadSize> head_{};
  std::size_t head_size_ = 0;
};

enum class Format { kEmpty, kUnknown, kPng, kPgm, kPfmGray, kPfmColour };

bool is_space(int c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};

Format detect(const InputFile& in) {
  const unsigned char* h = in.head();
  const std::size_t n = in.head_size();
  if (n == 0) return Format::kEmpty;
  // A file cut short inside the signature is still recognisably a PNG, and
  // "truncated" helps more than "unknown format".
  if (n >= 4 && std::memcmp(h, kPngSignature.data(), std::min(n, kPngSignature.size())) == 0) {
    return Format::kPng;
  }
  if (n < 3 || h[0] != 'P') return Format::kUnknown;
  // Netpbm allows a comment right after the magic number; PFM does not.
  if ((h[1] == '2' || h[1] == '5') && (is_space(h[2]) || h[2] == '#')) return Format::kPgm;
  if (h[1] == 'f' && is_space(h[2])) return Format::kPfmGray;
  if (h[1] == 'F' && is_space(h[2])) return Format::kPfmColour;
  return Format::kUnknown;
}

const char* format_name(Format format) {
  switch (format) {
    case Format::kPng:
      return "a PNG file";
    case Format::kPgm:
      return "a PGM file";
    case Format::kPfmGray:
    case Format::kPfmColour:
      return "a PFM file";
    default:
      return "an unknown file";
  }
}

// Problems every reader reports the same way; returns for a known format.
void reject_unreadable(const std::string& path, const InputFile& in, Format format) {
  if (in.error() != 0) fail_errno(path, "cannot read", in.error());
  if (format == Format::kEmpty) fail(path, "file is empty");
  if (format == Format::kUnknown) fail(path, "not a PNG, PGM or PFM file");
}

// ---------------------------------------------------------------------------
// Netpbm text fields

// One whitespace-separated header field or plain-PGM sample. Only a prefix of
// the text is kept: enough to parse any sane number and to quote in a message,
// without letting a hostile file grow the string.
struct Token {
  bool found = false;
  bool numeric = true;  // only digits
  std::uint64_t value = 0;
  std::string text;
  bool clipped = false;

  // The digits as written minus leading zeros, so huge values print exactly.
  std::string number_text() const {
    const std::size_t first = text.find_first_not_of('0');
    std::string digits = first == std::string::npos ? "0" : text.substr(first);
    return clipped ? digits + "..." : digits;
  }
  std::string quoted() const {
    const std::size_t kShown = 24;
    std::string shown = printable(text.substr(0, kShown));
    if (clipped || text.size() > kShown) shown += "...";
    return "'" + shown + "'";
  }
};

constexpr std::size_t kMaxTokenChars = 128;

// Skips whitespace (and '#' comments, if allowed) and reads one token. The one
// character that ends it is consumed, which is what Netpbm requires between
// the last header field and raw data. A comment ending a token counts as that
// character, as in the Netpbm library.
void next_token(InputFile& in, bool comments, Token& token) {
  token.found = false;
  token.numeric = true;
  token.value = 0;
  token.text.clear();
  token.clipped = false;
  const auto skip_comment = [&in]() {
    int c = in.get();
    while (c != EOF && c != '\n' && c != '\r') c = in.get();
  };
  int c = in.get();
  while (c != EOF && (is_space(c) || (comments && c == '#'))) {
    if (c == '#') skip_comment();
    c = in.get();
  }
  if (c == EOF) return;
  token.found = true;
  constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();
  while (c != EOF && !is_space(c) && !(comments && c == '#')) {
    if (token.text.size() < kMaxTokenChars) {
      token.text += static_cast<char>(c);
    } else {
      token.clipped = true;
    }
    if (c >= '0' && c <= '9') {
      const auto digit = static_cast<std::uint64_t>(c - '0');
      token.value = token.value > (kSaturated - digit) / 10 ? kSaturated : token.value * 10 + digit;
    } else {
      token.numeric = false;
    }
    c = in.get();
  }
  if (c == '#') skip_comment();
}

struct Dimensions {
  std::uint64_t width;
  std::uint64_t height;
};

// Reads the width and height fields shared by PGM and PFM and checks them
// against the limit.
Dimensions read_dimensions(const std::string& path, InputFile& in, bool comments,
                           const char* format) {
  Token width;
  Token height;
  const std::array<std::pair<Token*, const char*>, 2> fields = {
      {{&width, "width"}, {&height, "height"}}};
  for (const auto& [token, name] : fields) {
    next_token(in, comments, *token);
    if (in.error() != 0) fail_errno(path, "cannot read", in.error());
    if (!token->found)
      fail(path, std::string("truncated ") + format + " header (missing " + name + ")");
    if (!token->numeric) {
      fail(path, std::string("invalid ") + format + " header: " + name + " is not a number (got " +
                     token->quoted() + ")");
    }
  }
  const auto max = static_cast<std::uint64_t>(kMaxImageDimension);
  check_dimensions(path, width.number_text(), height.number_text(),
                   width.value == 0 || height.value == 0, width.value > max || height.value > max);
  return {width.value, height.value};
}

// ---------------------------------------------------------------------------
// PGM

golden::HeightMap read_pgm(const std::string& path, InputFile& in) {
  in.get();
  const bool plain = in.get() == '2';
  const Dimensions size = read_dimensions(path, in, true, "PGM");
  Token token;
  next_token(in, true, token);
  if (in.error() != 0) fail_errno(path, "cannot read", in.error());
  if (!token.found) fail(path, "truncated PGM header (missing maxval)");
  if (!token.numeric) {
    fail(path, "invalid PGM header: maxval is not a number (got " + token.quoted() + ")");
  }
  if (token.value == 0 || token.value > 65535) {
    fail(path, "invalid PGM header: maxval " + token.number_text() + " is outside 1..65535");
  }
  const std::uint64_t maxval = token.value;
  const auto max = static_cast<double>(maxval);
  const int width = static_cast<int>(size.width);
  const int height = static_cast<int>(size.height);
  const std::uint64_t expected = size.width * size.height;
  const auto truncated = [&](std::uint64_t got) {
    if (in.error() != 0) fail_errno(path, "cannot read", in.error());
    fail(path, "truncated PGM data (expected " + std::to_string(expected) + " samples, got " +
                   std::to_string(got) + ")");
  };
  const auto check_sample = [&](std::uint64_t sample, const std::string& text, int i, int j) {
    if (sample > maxval) {
      fail(path, "sample " + text + " exceeds maxval " + std::to_string(maxval) + " at " +
                     position(i, j));
    }
  };

  golden::HeightMap map(width, height);
  if (plain) {
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        next_token(in, true, token);
        if (!token.found) truncated(static_cast<std::uint64_t>(j) * size.width + i);
        if (!token.numeric) {
          fail(path, "invalid PGM data: sample at " + position(i, j) + " is not a number (got " +
                         token.quoted() + ")");
        }
        check_sample(token.value, token.number_text(), i, j);
        map.at(i, j) = static_cast<double>(token.value) / max;
      }
    }
    return map;
  }

  const std::size_t bytes_per_sample = maxval < 256 ? 1 : 2;
  std::vector<unsigned char> row(static_cast<std::size_t>(width) * bytes_per_sample);
  for (int j = 0; j < height; ++j) {
    const std::size_t got = in.read(row.data(), row.size());
    if (got < row.size())
      truncated(static_cast<std::uint64_t>(j) * size.width + got / bytes_per_sample);
    for (int i = 0; i < width; ++i) {
      const std::size_t k = static_cast<std::size_t>(i) * bytes_per_sample;
      // Netpbm stores 16-bit samples most significant byte first.
      const std::uint64_t sample =
          bytes_per_sample == 1 ? row[k] : (std::uint64_t{row[k]} << 8) | row[k + 1];
      check_sample(sample, std::to_string(sample), i, j);
      map.at(i, j) = static_cast<double>(sample) / max;
    }
  }
  return map;
}

// ---------------------------------------------------------------------------
// PFM

golden::Image read_pfm_data(const std::string& path, InputFile& in) {
  in.get();
  in.get();
  const Dimensions size = read_dimensions(path, in, false, "PFM");
  Token token;
  next_token(in, false, token);
  if (in.error() != 0) fail_errno(path, "cannot read", in.error());
  if (!token.found) fail(path, "truncated PFM header (missing scale)");
  double scale = 0.0;
  {
    const char* first = token.text.data();
    const char* last = first + token.text.size();
    if (first != last && *first == '+') ++first;
    const auto [end, ec] = std::from_chars(first, last, scale);
    if (ec != std::errc() || end != last || token.clipped || !std::isfinite(scale) ||
        scale == 0.0) {
      fail(path, "invalid PFM header: scale must be a nonzero finite number (got " +
                     token.quoted() + ")");
    }
  }
  // The sign of the scale gives the byte order; its magnitude is a unit
  // that nothing here uses.
  const bool little_endian = scale < 0.0;
  const int width = static_cast<int>(size.width);
  const int height = static_cast<int>(size.height);

  golden::Image image(width, height);
  std::vector<unsigned char> row(static_cast<std::size_t>(width) * 4);
  for (int k = 0; k < height; ++k) {
    const std::size_t got = in.read(row.data(), row.size());
    if (got < row.size()) {
      if (in.error() != 0) fail_errno(path, "cannot read", in.error());
      fail(path, "truncated PFM data (expected " + std::to_string(size.width * size.height) +
                     " samples, got " +
                     std::to_string(static_cast<std::uint64_t>(k) * size.width + got / 4) + ")");
    }
    const int j = height - 1 - k;  // the file stores the bottom row first
    for (int i = 0; i < width; ++i) {
      const unsigned char* b = row.data() + static_cast<std::size_t>(i) * 4;
      const std::uint32_t bits = little_endian
                                     ? std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 |
                                           std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24
                                     : std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 |
                                           std::uint32_t{b[1]} << 16 | std::uint32_t{b[0]} << 24;
      float sample = 0.0f;
      static_assert(sizeof(sample) == sizeof(bits));
      std::memcpy(&sample, &bits, sizeof(sample));
      if (!std::isfinite(sample)) fail(path, "sample at " + position(i, j) + " is not finite");
      image.at(i, j) = sample;
    }
  }
  return image;
}

// ---------------------------------------------------------------------------
// libpng glue. libpng reports errors by longjmp, which must not cross a frame
// holding objects with destructors, and a C++ exception must not cross libpng
// frames. So each call into libpng that may fail sits in a small function whose
// only state is its (never modified) parameters; it returns false after an
// error, and the caller, an ordinary C++ frame, turns that into a FileError.

constexpr png_alloc_size_t kMaxPngChunkBytes = 64u << 20;

struct PngErrorSink {
  char message[256] = "unknown error";
  bool extra_image_data = false;  // more rows than the header says
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message != nullptr ? message : "?");
  for (char& c : sink->message) {
    if (c != '\0' && (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)) c = '?';
  }
  png_longjmp(png, 1);
}

// Warnings (unknown chunks, odd gamma values...) do not stop a read, and the
// CLI owns stderr. Image data beyond the header's rows is libpng's benign
// error, a warning here; the reader refuses it (a file that says 2 rows and
// holds 6 is not the image it says it is).
void on_png_warning(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  if (message != nullptr && (std::strstr(message, "xtra compressed data") != nullptr ||
                             std::strstr(message, "oo much image data") != nullptr)) {
    sink->extra_image_data = true;
  }
}

void on_png_read(png_structp png, png_bytep out, std::size_t size) {
  auto* in = static_cast<InputFile*>(png_get_io_ptr(png));
  if (in->read(out, size) != size)
    png_error(png, in->error() != 0 ? "read error" : "unexpected end of file");
}

struct PngHeader {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
};

bool png_read_header(png_structp png, png_infop info, InputFile* in, PngHeader* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, in, on_png_read);
  png_read_info(png, info);
  png_get_IHDR(png, info, &header->width, &header->height, &header->bit_depth, &header->color_type,
               nullptr, nullptr, nullptr);
  return true;
}

bool png_read_pixels(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_packing(png);  // depths below 8: one byte per sample, value unscaled
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);  // reads up to IEND, so CRC errors and truncation show
  return true;
}

class PngReadStruct {
 public:
  explicit PngReadStruct(PngErrorSink* sink)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, sink, on_png_error, on_png_warning)),
        info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {
    // No chunk is read whole beyond this (image data are streamed): a tEXt
    // chunk whose length field says 2 GB fails at once instead of being
    // allocated.
    if (png_ != nullptr) png_set_chunk_malloc_max(png_, kMaxPngChunkBytes);
  }
  PngReadStruct(const PngReadStruct&) = delete;
  PngReadStruct& operator=(const PngReadStruct&) = delete;
  ~PngReadStruct() { png_destroy_read_struct(&png_, &info_, nullptr); }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

std::string png_kind(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grayscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grayscale with alpha";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    default:
      return "colour type " + std::to_string(color_type);
  }
}

// Decoded samples of a PNG the caller has accepted, bytes_per_pixel per pixel,
// rows top first.
struct PngPixels {
  PngHeader header;
  std::size_t row_bytes = 0;
  std::vector<png_byte> bytes;
};

// Reads a PNG; accept() sees the header first and throws for kinds the caller
// does not take, and returns the bytes per decoded pixel.
// Walks the chunk headers (length, type) without reading their data: a chunk
// that claims more bytes than the file has left is refused before libpng
// allocates its buffer (a 40-byte file whose tEXt says 2 GB would otherwise
// cost 2 GB of memory before failing).
void check_png_chunk_lengths(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return;  // the reader reports it
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  long at = 8;  // after the signature
  unsigned char h[8];
  while (size > 0 && at + 8 <= size && std::fseek(f, at, SEEK_SET) == 0 &&
         std::fread(h, 1, 8, f) == 8) {
    const std::uint64_t length = std::uint64_t{h[0]} << 24 | std::uint64_t{h[1]} << 16 |
                                 std::uint64_t{h[2]} << 8 | std::uint64_t{h[3]};
    const auto left = static_cast<std::uint64_t>(size - at - 8);
    if (length + 4 > left) {
      std::string type;
      for (int i = 4; i < 8; ++i) type += std::isalpha(h[i]) != 0 ? static_cast<char>(h[i]) : '?';
      std::fclose(f);
      fail(path, "truncated or corrupt PNG data (unexpected end of file: chunk '" + type +
                     "' at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                     " bytes and its CRC; the file ends " + std::to_string(left) + " bytes later)");
    }
    if (std::memcmp(h + 4, "IEND", 4) == 0) break;
    at += 12 + static_cast<long>(length);
  }
  std::fclose(f);
}

PngPixels read_png(const std::string& path, InputFile& in,
                   const std::function<std::size_t(const PngHeader&)>& accept) {
  check_png_chunk_lengths(path);
  // libpng would report a bad size only as a generic IHDR error (and accepts
  // widths up to a million), so check the size in the raw header first.
  if (in.head_size() == kHeadSize && std::memcmp(in.head() + 12, "IHDR", 4) == 0) {
    const auto be32 = [](const unsigned char* p) {
      return std::uint64_t{p[0]} << 24 | std::uint64_t{p[1]} << 16 | std::uint64_t{p[2]} << 8 |
             std::uint64_t{p[3]};
    };
    check_dimensions(path, be32(in.head() + 16), be32(in.head() + 20));
  }
  PngErrorSink sink;
  PngReadStruct reader(&sink);
  if (reader.info() == nullptr) fail(path, "cannot read PNG: out of memory");
  const auto corrupt = [&]() {
    if (in.error() != 0) fail_errno(path, "cannot read", in.error());
    fail(path, std::string("truncated or corrupt PNG data (") + sink.message + ")");
  };
  PngPixels pixels;
  if (!png_read_header(reader.png(), reader.info(), &in, &pixels.header)) corrupt();
  check_dimensions(path, pixels.header.width, pixels.header.height);
  pixels.row_bytes = static_cast<std::size_t>(pixels.header.width) * accept(pixels.header);
  pixels.bytes.resize(pixels.row_bytes * pixels.header.height);
  std::vector<png_bytep> rows(pixels.header.height);
  for (std::size_t j = 0; j < rows.size(); ++j)
    rows[j] = pixels.bytes.data() + j * pixels.row_bytes;
  if (!png_read_pixels(reader.png(), reader.info(), rows.data())) corrupt();
  if (sink.extra_image_data) {
    fail(path, "the PNG holds more image data than its header's " +
                   std::to_string(pixels.header.width) + "x" +
                   std::to_string(pixels.header.height) + " pixels");
  }
  return pixels;
}

golden::HeightMap read_png_height_map(const std::string& path, InputFile& in) {
  const PngPixels pixels = read_png(path, in, [&path](const PngHeader& header) -> std::size_t {
    if (header.color_type != PNG_COLOR_TYPE_GRAY) {
      fail(path, "height map must be a grayscale image, got " + png_kind(header.color_type));
    }
    return header.bit_depth == 16 ? 2 : 1;
  });
  const int depth = pixels.header.bit_depth;
  const double max = static_cast<double>((1u << depth) - 1u);
  const int width = static_cast<int>(pixels.header.width);
  const int height = static_cast<int>(pixels.header.height);
  golden::HeightMap map(width, height);
  for (int j = 0; j < height; ++j) {
    const png_byte* row = pixels.bytes.data() + static_cast<std::size_t>(j) * pixels.row_bytes;
    for (int i = 0; i < width; ++i) {
      // PNG stores 16-bit samples most significant byte first.
      const unsigned sample = depth == 16 ? (unsigned{row[2 * i]} << 8) | row[2 * i + 1] : row[i];
      map.at(i, j) = static_cast<double>(sample) / max;
    }
  }
  return map;
}

// ---------------------------------------------------------------------------
// Output

// An open temporary file. Like InputFile it records errors instead of
// throwing, for the libpng write callback.
class OutputFile {
 public:
  OutputFile(const std::string& temp_path, const std::string& path) : path_(path) {
    file_ = std::fopen(temp_path.c_str(), "wb");
    if (file_ == nullptr) fail_errno(path_, "cannot write", errno);
  }
  // Into memory (encode_png): every write appends to *bytes.
  explicit OutputFile(std::string* bytes) : path_("(memory)"), bytes_(bytes) {}
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() {
    if (file_ != nullptr) std::fclose(file_);
  }

  bool write(const void* data, std::size_t size) {
    if (error_ != 0) return false;
    if (bytes_ != nullptr) {
      bytes_->append(static_cast<const char*>(data), size);
      return true;
    }
    errno = 0;
    if (std::fwrite(data, 1, size, file_) != size) {
      error_ = errno != 0 ? errno : EIO;
      return false;
    }
    return true;
  }
  void write_or_throw(const void* data, std::size_t size) {
    if (!write(data, size)) fail_errno(path_, "cannot write", error_);
  }
  int error() const { return error_; }

  // Buffered data may fail to reach the disk only now (a full disk, a quota).
  void close() {
    std::FILE* file = file_;
    file_ = nullptr;
    errno = 0;
    if (std::fclose(file) != 0 && error_ == 0) error_ = errno != 0 ? errno : EIO;
    if (error_ != 0) fail_errno(path_, "cannot write", error_);
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string* bytes_ = nullptr;
  int error_ = 0;
};

// Written into `outputs`; a failed rename is commit()'s to report.
void write_file(OutputSet& outputs, const std::string& path,
                const std::function<void(OutputFile&)>& body) {
  try {
    outputs.write(path, [&](const std::string& temp_path) {
      OutputFile out(temp_path, path);
      body(out);
      out.close();
    });
  } catch (const std::bad_alloc&) {
    fail(path, "cannot write: out of memory");
  }
}

void on_png_write(png_structp png, png_bytep data, std::size_t size) {
  auto* out = static_cast<OutputFile*>(png_get_io_ptr(png));
  if (!out->write(data, size)) png_error(png, "write error");
}

// Without this libpng would fflush() the io pointer as if it were a FILE*.
void on_png_flush(png_structp) {}

struct PngWriteJob {
  OutputFile* out;
  png_uint_32 width;
  png_uint_32 height;
  int color_type;
  const void* image;
  void (*pack_row)(const void* image, int j, png_bytep row);
  png_bytep row;
};

// Kept out of png_write_all so that its loop counter is not a local of the
// frame that calls setjmp.
void png_write_rows(png_structp png, png_infop info, const PngWriteJob& job) {
  png_set_write_fn(png, job.out, on_png_write, on_png_flush);
  png_set_IHDR(png, info, job.width, job.height, 8, job.color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (png_uint_32 j = 0; j < job.height; ++j) {
    job.pack_row(job.image, static_cast<int>(j), job.row);
    png_write_row(png, job.row);
  }
  png_write_end(png, nullptr);
}

bool png_write_all(png_structp png, png_infop info, const PngWriteJob* job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_write_rows(png, info, *job);
  return true;
}

class PngWriteStruct {
 public:
  explicit PngWriteStruct(PngErrorSink* sink)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, on_png_error, on_png_warning)),
        info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {
    // No chunk is read whole beyond this (image data are streamed): a tEXt
    // chunk whose length field says 2 GB fails at once instead of being
    // allocated.
    if (png_ != nullptr) png_set_chunk_malloc_max(png_, kMaxPngChunkBytes);
  }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;
  ~PngWriteStruct() { png_destroy_write_struct(&png_, &info_); }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

template <typename T>
void encode_png_image(OutputFile& out, const std::string& path, const golden::Grid<T>& image,
                      int color_type, std::size_t channels,
                      void (*pack_row)(const void*, int, png_bytep)) {
    PngErrorSink sink;
    PngWriteStruct writer(&sink);
    if (writer.info() == nullptr) fail(path, "cannot write: out of memory");
    std::vector<png_byte> row(static_cast<std::size_t>(image.width) * channels);
    const PngWriteJob job{&out,
                          static_cast<png_uint_32>(image.width),
                          static_cast<png_uint_32>(image.height),
                          color_type,
                          &image,
                          pack_row,
                          row.data()};
    if (!png_write_all(writer.png(), writer.info(), &job)) {
      if (out.error() != 0) fail_errno(path, "cannot write", out.error());
      fail(path, std::string("cannot encode PNG (") + sink.message + ")");
    }
}

template <typename T>
void write_png_image(OutputSet& outputs, const std::string& path, const golden::Grid<T>& image,
                     int color_type, std::size_t channels,
                     void (*pack_row)(const void*, int, png_bytep)) {
  check_writable(path, image);
  write_file(outputs, path, [&](OutputFile& out) {
    encode_png_image(out, path, image, color_type, channels, pack_row);
  });
}

void pack_gray_row(const void* image, int j, png_bytep row) {
  const auto& gray = *static_cast<const Gray8Image*>(image);
  std::memcpy(row, &gray.at(0, j), static_cast<std::size_t>(gray.width));
}

void pack_rgb_row(const void* image, int j, png_bytep row) {
  const auto& rgb = *static_cast<const Rgb8Image*>(image);
  for (int i = 0; i < rgb.width; ++i) {
    const Rgb8& p = rgb.at(i, j);
    row[3 * i] = p.r;
    row[3 * i + 1] = p.g;
    row[3 * i + 2] = p.b;
  }
}

template <typename T>
std::string encode_png_bytes(const golden::Grid<T>& image, int color_type, std::size_t channels,
                             void (*pack_row)(const void*, int, png_bytep)) {
  check_writable("(memory)", image);
  std::string bytes;
  OutputFile out(&bytes);
  encode_png_image(out, "(memory)", image, color_type, channels, pack_row);
  return bytes;
}

}  // namespace

golden::HeightMap load_height_map(const std::string& path) {
  try {
    InputFile in(path);
    const Format format = detect(in);
    reject_unreadable(path, in, format);
    switch (format) {
      case Format::kPng:
        return read_png_height_map(path, in);
      case Format::kPgm:
        return read_pgm(path, in);
      default:
        fail(path, std::string("height map must be a PNG or PGM file, got ") + format_name(format));
    }
  } catch (const std::bad_alloc&) {
    fail(path, "cannot read: out of memory");
  }
}

Rgb8Image load_rgb8_png(const std::string& path) {
  try {
    InputFile in(path);
    const Format format = detect(in);
    reject_unreadable(path, in, format);
    if (format != Format::kPng) {
      fail(path, std::string("expected an 8-bit RGB PNG, got ") + format_name(format));
    }
    const PngPixels pixels = read_png(path, in, [&path](const PngHeader& header) -> std::size_t {
      if (header.color_type != PNG_COLOR_TYPE_RGB || header.bit_depth != 8) {
        fail(path, "expected an 8-bit RGB PNG, got " + std::to_string(header.bit_depth) + "-bit " +
                       png_kind(header.color_type));
      }
      return 3;
    });
    const int width = static_cast<int>(pixels.header.width);
    const int height = static_cast<int>(pixels.header.height);
    Rgb8Image image(width, height);
    for (int j = 0; j < height; ++j) {
      const png_byte* row = pixels.bytes.data() + static_cast<std::size_t>(j) * pixels.row_bytes;
      for (int i = 0; i < width; ++i) image.at(i, j) = {row[3 * i], row[3 * i + 1], row[3 * i + 2]};
    }
    return image;
  } catch (const std::bad_alloc&) {
    fail(path, "cannot read: out of memory");
  }
}

golden::Image read_pfm(const std::string& path) {
  try {
    InputFile in(path);
    const Format format = detect(in);
    reject_unreadable(path, in, format);
    if (format == Format::kPfmColour) {
      fail(path, "colour PFM (PF) is not supported, expected a grayscale PFM (Pf)");
    }
    if (format != Format::kPfmGray)
      fail(path, std::string("expected a PFM file, got ") + format_name(format));
    return read_pfm_data(path, in);
  } catch (const std::bad_alloc&) {
    fail(path, "cannot read: out of memory");
  }
}

void write_png(OutputSet& outputs, const std::string& path, const Gray8Image& image) {
  write_png_image(outputs, path, image, PNG_COLOR_TYPE_GRAY, 1, pack_gray_row);
}

void write_png(OutputSet& outputs, const std::string& path, const Rgb8Image& image) {
  write_png_image(outputs, path, image, PNG_COLOR_TYPE_RGB, 3, pack_rgb_row);
}

void write_png(const std::string& path, const Gray8Image& image) {
  OutputSet outputs;
  write_png(outputs, path, image);
  outputs.commit();
}

void write_png(const std::string& path, const Rgb8Image& image) {
  OutputSet outputs;
  write_png(outputs, path, image);
  outputs.commit();
}

void write_pfm(const std::string& path, const golden::Image& image) {
  OutputSet outputs;
  write_pfm(outputs, path, image);
  outputs.commit();
}

void write_pfm(OutputSet& outputs, const std::string& path, const golden::Image& image) {
  check_writable(path, image);
  // Checked before anything is written, so a bad sample costs no I/O.
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i) {
      const double v = image.at(i, j);
      if (!std::isfinite(v)) fail(path, "sample at " + position(i, j) + " is not finite");
      // Converting a double beyond the float range is undefined behaviour.
      if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
        fail(path, "sample at " + position(i, j) + " is outside the 32-bit float range");
      }
    }
  }
  write_file(outputs, path, [&image](OutputFile& out) {
    const std::string header =
        "Pf\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    out.write_or_throw(header.data(), header.size());
    std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * 4);
    for (int j = image.height - 1; j >= 0; --j) {
      for (int i = 0; i < image.width; ++i) {
        const auto sample = static_cast<float>(image.at(i, j));
        std::uint32_t bits = 0;
        std::memcpy(&bits, &sample, sizeof(bits));
        unsigned char* b = row.data() + static_cast<std::size_t>(i) * 4;
        b[0] = static_cast<unsigned char>(bits);
        b[1] = static_cast<unsigned char>(bits >> 8);
        b[2] = static_cast<unsigned char>(bits >> 16);
        b[3] = static_cast<unsigned char>(bits >> 24);
      }
      out.write_or_throw(row.data(), row.size());
    }
  });
}

std::string encode_png(const Gray8Image& image) {
  return encode_png_bytes(image, PNG_COLOR_TYPE_GRAY, 1, pack_gray_row);
}

std::string encode_png(const Rgb8Image& image) {
  return encode_png_bytes(image, PNG_COLOR_TYPE_RGB, 3, pack_rgb_row);
}

}  // namespace bm::cli
