#include "proxnav/io/map_server.hpp"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "proxnav/common/atomic_file.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"

#include "yaml_reader.hpp"
#include "yaml_text.hpp"

namespace proxnav::io {

namespace fs = std::filesystem;

std::string to_string(MapMode m) {
  switch (m) {
    case MapMode::kTrinary: return "trinary";
    case MapMode::kScale: return "scale";
    case MapMode::kRaw: return "raw";
  }
  return "trinary";
}

namespace {

/// A decoded image as Nav2's map_io sees it through GraphicsMagick (16-bit quanta, 0..65535),
/// row 0 = top: per pixel the sum of its red, green and blue quanta (a grey pixel counts three
/// times), and its alpha quantum (65535 = opaque; empty when the image has no alpha channel).
struct MapImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> rgb_sum;
  std::vector<std::uint16_t> alpha;
};
constexpr std::uint32_t kMaxQuantum = 65535;

/// A sample of `bits` bits (or a PGM value of maxval `maxval`) as a 16-bit quantum.
std::uint16_t to_quantum(long long v, long long maxval) {
  if (maxval == kMaxQuantum) return static_cast<std::uint16_t>(v);
  if (maxval == 255) return static_cast<std::uint16_t>(v * 257);
  return static_cast<std::uint16_t>(std::lround(static_cast<double>(v) * kMaxQuantum / static_cast<double>(maxval)));
}

constexpr std::uintmax_t kMaxImageFileBytes = 1ull << 30;

void check_size(const std::string& shown, long long w, long long h, int line = 0, int col = 0) {
  if (w < 1 || h < 1) throw LoadError(shown, line, col, "image has no pixels (width and height must be >= 1)");
  if (w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells) {
    throw LoadError(shown, line, col,
                    "image " + std::to_string(w) + "x" + std::to_string(h) +
                        " exceeds the size limit (" + std::to_string(kMaxMapSide) + " per side, " +
                        std::to_string(kMaxMapCells) + " cells)");
  }
}

/// Tokenizer over a PGM header or P2 body, tracking line:column (1-based) and byte offset.
class PgmReader {
 public:
  PgmReader(const std::string& bytes, std::string shown) : b_(bytes), shown_(std::move(shown)) {}

  /// Skips whitespace and comments; returns false at end of file.
  bool skip_space() {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') advance();
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
        advance();
      } else {
        return true;
      }
    }
    return false;
  }

  /// Reads a decimal integer in [lo, hi]; `what` names it in errors.
  long long integer(const char* what, long long lo, long long hi) {
    if (!skip_space()) {
      throw LoadError(shown_, line_, col_,
                      std::string("unexpected end of file at byte ") + std::to_string(pos_) +
                          ": expected " + what);
    }
    const int l = line_, c = col_;
    const std::size_t start = pos_;
    long long v = 0;
    bool overflow = false;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') {
      v = v * 10 + (b_[pos_] - '0');
      if (v > 1000000000000LL) overflow = true, v = 1000000000000LL;
      advance();
    }
    if (pos_ == start) {
      throw LoadError(shown_, l, c,
                      std::string("expected ") + what + " (a non-negative integer) at byte " +
                          std::to_string(start) + ", found '" + printable(b_[start]) + "'");
    }
    if (overflow || v < lo || v > hi) {
      throw LoadError(shown_, l, c,
                      std::string(what) + " out of range: expected " + std::to_string(lo) + ".." +
                          std::to_string(hi) + ", found " + b_.substr(start, std::min<std::size_t>(pos_ - start, 20)));
    }
    return v;
  }

  void advance() {
    if (b_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }
  int col() const { return col_; }

  static std::string printable(char c) {
    if (c >= 32 && c < 127) return std::string(1, c);
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
    return buf;
  }

 private:
  const std::string& b_;
  std::string shown_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

MapImage read_pgm(const std::string& b, const std::string& shown) {
  PgmReader r(b, shown);
  const bool binary = b[1] == '5';
  r.advance();
  r.advance();
  if (r.pos() < b.size() && !std::isspace(static_cast<unsigned char>(b[r.pos()])) && b[r.pos()] != '#') {
    throw LoadError(shown, 1, 3, "expected whitespace after the PGM magic number");
  }
  const long long w = r.integer("image width", 1, kMaxMapSide);
  r.skip_space();
  const int hl = r.line(), hc = r.col();
  const long long h = r.integer("image height", 1, kMaxMapSide);
  check_size(shown, w, h, hl, hc);
  const long long maxval = r.integer("maximum grey value", 1, 65535);
  MapImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w * h);
  auto grey = [maxval](long long v) -> std::uint32_t { return 3u * to_quantum(v, maxval); };
  if (binary) {
    // Exactly one whitespace byte separates maxval from the pixel data.
    if (r.pos() >= b.size() || !std::isspace(static_cast<unsigned char>(b[r.pos()]))) {
      throw LoadError(shown, r.line(), r.col(),
                      "expected one whitespace byte after the maximum grey value at byte " +
                          std::to_string(r.pos()));
    }
    const std::size_t data = r.pos() + 1;
    const std::size_t bpp = maxval < 256 ? 1 : 2;
    const std::size_t need = n * bpp;
    const std::size_t have = b.size() - std::min(b.size(), data);
    if (have < need) {
      throw LoadError(shown, 0, 0,
                      "truncated PGM pixel data: expected " + std::to_string(need) +
                          " bytes from byte offset " + std::to_string(data) + ", found " +
                          std::to_string(have));
    }
    // Bytes after the pixels mean the header was misread: a CRLF after the maximum grey value
    // makes its '\n' the first pixel and shifts the image by one (one more image, as netpbm
    // allows, is not what a map is).
    if (have > need) {
      throw LoadError(shown, 0, 0,
                      std::to_string(have - need) + " byte(s) after the " + std::to_string(need) +
                          " bytes of PGM pixel data from byte offset " + std::to_string(data) +
                          " (a CRLF after the maximum grey value? exactly one whitespace byte may end the header)");
    }
    img.rgb_sum.resize(n);
    const auto* p = reinterpret_cast<const unsigned char*>(b.data() + data);
    for (std::size_t i = 0; i < n; ++i) {
      const long long v = bpp == 1 ? p[i] : (p[2 * i] << 8) | p[2 * i + 1];
      if (v > maxval) {
        throw LoadError(shown, 0, 0,
                        "pixel value " + std::to_string(v) + " above the maximum " +
                            std::to_string(maxval) + " at byte offset " + std::to_string(data + i * bpp));
      }
      img.rgb_sum[i] = grey(v);
    }
  } else {
    // Each value takes at least one digit and one separator: check before allocating.
    const std::size_t have = b.size() - std::min(b.size(), r.pos());
    if (have < 2 * n) {
      throw LoadError(shown, 0, 0,
                      "truncated PGM pixel data: " + std::to_string(n) + " pixel values need at least " +
                          std::to_string(2 * n) + " bytes from byte offset " + std::to_string(r.pos()) +
                          ", found " + std::to_string(have));
    }
    img.rgb_sum.resize(n);
    for (std::size_t i = 0; i < n; ++i) img.rgb_sum[i] = grey(r.integer("pixel value", 0, maxval));
    // As for P5: more values than width x height mean the header was misread (a width of 2 for
    // rows of 3); they were ignored, and the map came out sheared without a word.
    if (r.skip_space()) {
      throw LoadError(shown, r.line(), r.col(),
                      "more pixel values than the header's " + std::to_string(n) +
                          " (width x height): the first extra one is here");
    }
  }
  return img;
}

/// libpng's low-level reader over bytes in memory. Errors longjmp back to decode(); nothing with a
/// destructor lives in decode() between its setjmp and the end of reading.
struct PngDecoder {
  const std::string& bytes;
  std::size_t offset = 0;
  char error[256] = {};
  png_structp png = nullptr;
  png_infop info = nullptr;

  explicit PngDecoder(const std::string& b) : bytes(b) {}
  PngDecoder(const PngDecoder&) = delete;  // owns libpng's handles
  PngDecoder& operator=(const PngDecoder&) = delete;

  static void read(png_structp p, png_bytep out, png_size_t n) {
    auto* self = static_cast<PngDecoder*>(png_get_io_ptr(p));
    if (n > self->bytes.size() - self->offset) png_error(p, "unexpected end of file");
    std::memcpy(out, self->bytes.data() + self->offset, n);
    self->offset += n;
  }
  static void on_error(png_structp p, png_const_charp msg) {
    auto* self = static_cast<PngDecoder*>(png_get_error_ptr(p));
    std::snprintf(self->error, sizeof self->error, "%s", msg);
    png_longjmp(p, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}

  /// Reads the header (returns false with `error` set on failure).
  bool header(png_uint_32& w, png_uint_32& h) {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    if (!png) return std::snprintf(error, sizeof error, "out of memory"), false;
    info = png_create_info_struct(png);
    if (!info) return std::snprintf(error, sizeof error, "out of memory"), false;
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_read_fn(png, this, read);
    png_read_info(png, info);
    w = png_get_image_width(png, info);
    h = png_get_image_height(png, info);
    return true;
  }
  bool palette() const { return png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE; }
  /// Decodes into `rows` (height pointers, each of rowbytes()); grey of 1, 2 or 4 bits expands to
  /// 8 bits, tRNS to an alpha channel; 16-bit samples stay 16-bit (big-endian). A palette image
  /// gives one byte per pixel, its index: libpng's expansion would draw an index beyond the
  /// palette black without a word. No gamma or colour conversion: the samples as stored, like
  /// GraphicsMagick's pixel quanta.
  bool transform() {
    if (setjmp(png_jmpbuf(png))) return false;
    if (palette()) {
      png_set_packing(png);
    } else {
      png_set_expand(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return true;
  }
  bool pixels(png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    return true;
  }
  ~PngDecoder() { png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr); }
};

MapImage read_png(const std::string& bytes, const std::string& shown) {
  PngDecoder d(bytes);
  png_uint_32 w = 0, h = 0;
  if (!d.header(w, h)) throw LoadError(shown, 0, 0, std::string("invalid PNG: ") + d.error);
  check_size(shown, w, h);
  if (!d.transform()) throw LoadError(shown, 0, 0, std::string("invalid PNG: ") + d.error);
  const int channels = png_get_channels(d.png, d.info);
  const int depth = png_get_bit_depth(d.png, d.info);
  const std::size_t rowbytes = png_get_rowbytes(d.png, d.info);
  std::vector<png_byte> buf(rowbytes * h);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = buf.data() + y * rowbytes;
  if (!d.pixels(rows.data())) throw LoadError(shown, 0, 0, std::string("invalid PNG: ") + d.error);

  MapImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (d.palette()) {
    // Indices through PLTE, and tRNS as an alpha channel, as libpng's expansion would map them.
    png_colorp colours = nullptr;
    int entries = 0;
    png_get_PLTE(d.png, d.info, &colours, &entries);
    png_bytep trans = nullptr;
    int n_trans = 0;
    png_color_16p trans_colour = nullptr;
    if (png_get_valid(d.png, d.info, PNG_INFO_tRNS)) png_get_tRNS(d.png, d.info, &trans, &n_trans, &trans_colour);
    img.rgb_sum.resize(n);
    if (n_trans > 0) img.alpha.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const int index = buf[i];
      if (index >= entries) {
        // libpng's expansion pads the palette with black: a wall the image never drew.
        throw LoadError(shown, 0, 0, "invalid PNG: palette index " + std::to_string(index) + " (pixel " +
                                         std::to_string(i % w) + ", " + std::to_string(i / w) +
                                         ") is beyond its " + std::to_string(entries) + " palette entries");
      }
      const png_color& c = colours[index];
      img.rgb_sum[i] = (static_cast<std::uint32_t>(c.red) + c.green + c.blue) * 257u;
      if (n_trans > 0) img.alpha[i] = static_cast<std::uint16_t>((index < n_trans ? trans[index] : 255) * 257u);
    }
    return img;
  }
  const bool has_alpha = channels == 2 || channels == 4;
  const bool colour = channels >= 3;
  img.rgb_sum.resize(n);
  if (has_alpha) img.alpha.resize(n);
  const int bytes_per_sample = depth == 16 ? 2 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const png_byte* px = buf.data() + i * channels * bytes_per_sample;
    auto sample = [&](int c) -> std::uint32_t {
      return depth == 16 ? (static_cast<std::uint32_t>(px[2 * c]) << 8 | px[2 * c + 1]) : px[c] * 257u;
    };
    img.rgb_sum[i] = colour ? sample(0) + sample(1) + sample(2) : 3 * sample(0);
    if (has_alpha) img.alpha[i] = static_cast<std::uint16_t>(sample(colour ? 3 : 1));
  }
  return img;
}

/// Decodes a PGM (P5/P2) or PNG held in memory; `shown` names it in messages.
MapImage read_image_bytes(const std::string& bytes, const std::string& shown) {
  static const unsigned char kPngSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSig, 8) == 0) return read_png(bytes, shown);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) return read_pgm(bytes, shown);
  throw LoadError(shown, 1, 1, "unsupported image format: expected a PGM (P5 or P2) or PNG file");
}

// ---- YAML helpers ----


/// A map YAML's name and text: an empty value is located after its key (locate_value).
struct MapYaml {
  const std::string& file;
  const std::string& text;
};

LoadError error_at(const MapYaml& y, const YAML::Node& n, const std::string& msg) {
  const auto [line, col] = locate_value(&y.text, n);
  return LoadError(y.file, line, col, msg);
}

double as_number(const MapYaml& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) throw error_at(file, n, "'" + key + "': expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw error_at(file, n, "'" + key + "': expected a number, found '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) throw error_at(file, n, "'" + key + "': expected a finite number");
  return v;
}

/// Nav2 reads `negate` as an integer, any value but 0 meaning true; true and false are kept.
bool as_flag(const MapYaml& file, const YAML::Node& n, const std::string& key) {
  if (n.IsScalar()) {
    int i = 0;
    if (YAML::convert<int>::decode(n, i)) return i != 0;
    bool b = false;
    if (YAML::convert<bool>::decode(n, b)) return b;
  }
  throw error_at(file, n, "'" + key + "': expected an integer (0 false, any other true), true or false");
}

// Shortest decimal text that reads back to the same double.
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::uint8_t shade_to_cost(double shade, bool opaque, const MapMetadata& meta) {
  // Nav2 map_io: the occupancy probability of the pixel, then an OccupancyGrid value.
  const double occ = meta.negate ? shade : 1.0 - shade;
  int value = -1;  // OccupancyGrid: 0..100, -1 unknown
  switch (meta.mode) {
    case MapMode::kTrinary:
      value = meta.occupied_thresh < occ ? 100 : occ < meta.free_thresh ? 0 : -1;
      break;
    case MapMode::kScale:
      if (!opaque) value = -1;
      else if (meta.occupied_thresh < occ) value = 100;
      else if (occ < meta.free_thresh) value = 0;
      else value = static_cast<int>(std::rint((occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh) * 100.0));
      break;
    case MapMode::kRaw: {
      const double percent = std::round(shade * 255);
      value = percent >= 0.0 && percent <= 100.0 ? static_cast<int>(percent) : -1;
      break;
    }
  }
  // Nav2 StaticLayer::interpretValue (unknown kept, lethal threshold 100, trinary_costmap false).
  if (value < 0) return costmap::kNoInformation;
  if (value >= 100) return costmap::kLethalObstacle;
  return static_cast<std::uint8_t>(value / 100.0 * costmap::kLethalObstacle);
}

std::uint8_t pixel_to_cost(std::uint8_t v, std::uint8_t alpha, const MapMetadata& meta) {
  return shade_to_cost(v / 255.0, alpha == 255, meta);
}

namespace {

constexpr std::uintmax_t kMaxMapYamlBytes = 1u << 20;

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The YAML's keys into `meta` (meta.image = the image name as written); returns the image node.
YAML::Node parse_metadata(const std::string& text, const std::string& file, MapMetadata& meta) {
  const YAML::Node root = load_yaml_single_document(text, file, "a map YAML");
  const MapYaml y{file, text};
  if (!root.IsMap()) throw error_at(y, root, "expected a mapping with keys image, resolution, origin, ...");

  YAML::Node image_node, free_node, occupied_node;
  bool have_image = false, have_res = false, have_origin = false, have_free = false, have_occupied = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    const YAML::Node& v = kv.second;
    if (key == "image") {
      if (!v.IsScalar() || v.Scalar().empty()) throw error_at(y, v, "'image': expected a file name");
      image_node = v;
      have_image = true;
    } else if (key == "resolution") {
      meta.resolution = as_number(y, v, key);
      if (!(meta.resolution >= kMinResolution && meta.resolution <= kMaxResolution))
        throw error_at(y, v, "'resolution': expected a number from 0.001 to 100 [m/cell]");
      have_res = true;
    } else if (key == "origin") {
      if (!v.IsSequence() || v.size() != 3) {
        throw error_at(y, v, "'origin': expected a list of 3 numbers [x, y, yaw]");
      }
      meta.origin_x = as_number(y, v[0], "origin[0]");
      meta.origin_y = as_number(y, v[1], "origin[1]");
      meta.origin_yaw = as_number(y, v[2], "origin[2]");
      // An origin of 1e308 loaded, and its cell centres came out as inf (1e15 lost the half-cell
      // offset) until session 24.
      for (int i = 0; i < 2; ++i) {
        const double o = i == 0 ? meta.origin_x : meta.origin_y;
        if (std::abs(o) > kMaxOriginM)
          throw error_at(y, v[i], "'origin[" + std::to_string(i) + "]': expected a number within ±1e9 m, got " +
                                      number_text(o));
      }
      have_origin = true;
    } else if (key == "negate") {
      meta.negate = as_flag(y, v, key);
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const double t = as_number(y, v, key);
      if (t < 0.0 || t > 1.0) throw error_at(y, v, "'" + key + "': expected a number in [0, 1]");
      (key == "occupied_thresh" ? meta.occupied_thresh : meta.free_thresh) = t;
      (key == "occupied_thresh" ? occupied_node : free_node).reset(v);
      (key == "occupied_thresh" ? have_occupied : have_free) = true;
    } else if (key == "mode") {
      // Nav2's map_mode_from_string lower-cases the value first (Trinary, SCALE).
      const std::string given = v.IsScalar() ? v.Scalar() : std::string();
      std::string s = given;
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (s == "trinary") meta.mode = MapMode::kTrinary;
      else if (s == "scale") meta.mode = MapMode::kScale;
      else if (s == "raw") meta.mode = MapMode::kRaw;
      else throw error_at(y, v, "'mode': expected trinary, scale or raw (any case), found '" + given + "'");
    } else {
      throw error_at(y, kv.first,
                     "unknown key '" + key +
                         "' (expected image, resolution, origin, negate, occupied_thresh, free_thresh, mode)");
    }
  }
  if (!have_image) throw LoadError::at_key(file, "image", "missing required key (the PGM/PNG file name)");
  if (!have_res) throw LoadError::at_key(file, "resolution", "missing required key [m/cell]");
  if (!have_origin) throw LoadError::at_key(file, "origin", "missing required key [x, y, yaw]");
  // Strictly below in every mode (equal ones passed in trinary; save_map_server then refused the
  // map it had loaded), reported at the value the file gives.
  if (!(meta.free_thresh < meta.occupied_thresh)) {
    const std::string what = "expected free_thresh < occupied_thresh (" + number_text(meta.free_thresh) +
                             " >= " + number_text(meta.occupied_thresh) + ")";
    if (have_free) throw error_at(y, free_node, "'free_thresh': " + what);
    if (have_occupied) throw error_at(y, occupied_node, "'occupied_thresh': " + what);
    throw LoadError::at_key(file, "free_thresh", what);
  }

  meta.image = image_node.Scalar();
  return image_node;
}

LoadedMap build_map(const MapMetadata& meta, const MapImage& img) {
  LoadedMap out;
  out.meta = meta;
  out.map = costmap::Costmap2D(img.width, img.height, meta.resolution, meta.origin_x, meta.origin_y,
                               costmap::kFreeSpace);
  // Nav2 map_io: the shade is the mean of the red, green and blue quanta; in trinary mode an
  // alpha channel is averaged in as a fourth ("to preserve existing behavior"); in scale mode a
  // pixel that is not opaque is unknown. One cost per possible quantum sum.
  const bool alpha_in_mean = meta.mode == MapMode::kTrinary && !img.alpha.empty();
  const std::uint32_t channels = alpha_in_mean ? 4 : 3;
  std::vector<std::uint8_t> opaque_lut(channels * kMaxQuantum + 1);
  for (std::uint32_t sum = 0; sum < opaque_lut.size(); ++sum)
    opaque_lut[sum] = shade_to_cost(static_cast<double>(sum) / channels / kMaxQuantum, true, meta);
  const std::uint8_t translucent = shade_to_cost(0.0, false, meta);  // scale mode: unknown
  auto& data = out.map.data();
  for (int row = 0; row < img.height; ++row) {
    const int my = img.height - 1 - row;  // first image row = top of the map
    for (int x = 0; x < img.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(row) * img.width + x;
      std::uint32_t sum = img.rgb_sum[i];
      bool opaque = true;
      if (!img.alpha.empty()) {
        if (alpha_in_mean) sum += img.alpha[i];
        opaque = img.alpha[i] == kMaxQuantum;
      }
      data[out.map.index(x, my)] = meta.mode == MapMode::kScale && !opaque ? translucent : opaque_lut[sum];
    }
  }
  return out;
}

}  // namespace

LoadedMap load_map_server_file(const fs::path& yaml_path) {
  const std::string file = yaml_path.string();
  const std::string text = read_file_limited(yaml_path, kMaxMapYamlBytes, "map YAML file");
  MapMetadata meta;
  const YAML::Node image_node = parse_metadata(text, file, meta);
  fs::path image = meta.image;
  if (image.is_relative()) image = yaml_path.parent_path() / image;
  meta.image = image;
  if (const std::string why = unreadable_reason(image); !why.empty())
    throw error_at(MapYaml{file, text}, image_node, "'image': file '" + image.string() + "' " + (why == "not found" ? why : "is a directory"));
  return build_map(meta, read_image_bytes(read_file_limited(image, kMaxImageFileBytes, "image file"), image.string()));
}

LoadedMap parse_map_server(const std::string& yaml_text, const std::string& file,
                           const std::string& image_bytes, const fs::path& base_dir) {
  MapMetadata meta;
  (void)parse_metadata(yaml_text, file, meta);
  if (meta.image.is_relative()) meta.image = base_dir / meta.image;
  return build_map(meta, read_image_bytes(image_bytes, meta.image.string()));
}

costmap::Costmap2D load_map_server(const fs::path& yaml) { return load_map_server_file(yaml).map; }

fs::path map_image_path(const fs::path& yaml, MapMode mode) {
  fs::path image = yaml;
  image.replace_extension(mode == MapMode::kScale ? ".png" : ".pgm");
  return image;
}

void save_map_server(const costmap::Costmap2D& map, const fs::path& yaml, const SaveOptions& o) {
  if (!(o.free_thresh >= 0.0 && o.occupied_thresh <= 1.0 && o.free_thresh < o.occupied_thresh)) {
    throw std::invalid_argument("save_map_server: expected 0 <= free_thresh < occupied_thresh <= 1");
  }
  MapMetadata meta;
  meta.mode = o.mode;
  meta.occupied_thresh = o.occupied_thresh;
  meta.free_thresh = o.free_thresh;

  // Pixel for each cost: one that loads back to the same cost when the mode can express it.
  std::array<std::uint8_t, 256> pixel{};
  std::array<std::uint8_t, 256> alpha{};
  alpha.fill(255);
  std::array<std::uint8_t, 256> loads{};
  for (int v = 0; v < 256; ++v) loads[v] = pixel_to_cost(static_cast<std::uint8_t>(v), 255, meta);
  auto search = [&](int c) {
    int best = 0, best_err = 1 << 30;
    for (int v = 0; v < 256; ++v) {
      const int err = std::abs(static_cast<int>(loads[v]) - c);
      if (err < best_err) best = v, best_err = err;
    }
    return static_cast<std::uint8_t>(best);
  };
  for (int c = 0; c < 256; ++c) {
    switch (o.mode) {
      case MapMode::kRaw:
        // Nav2 map_saver (raw): the OccupancyGrid value 0..100 as the pixel, 255 unknown.
        pixel[c] = c == costmap::kNoInformation ? 255 : search(c);
        break;
      case MapMode::kTrinary: {
        // Nav2 map_saver's values: black occupied, white (254) free, grey 205 unknown.
        const int target = c == costmap::kNoInformation ? costmap::kNoInformation
                           : c >= costmap::kInscribedInflatedObstacle ? costmap::kLethalObstacle
                                                                      : costmap::kFreeSpace;
        const std::uint8_t canonical = target == costmap::kLethalObstacle ? 0 : target == costmap::kFreeSpace ? 254 : 205;
        pixel[c] = loads[canonical] == target ? canonical : search(target);
        break;
      }
      case MapMode::kScale:
        if (c == costmap::kNoInformation) {
          pixel[c] = 205;
          alpha[c] = 0;
        } else {
          pixel[c] = c == costmap::kLethalObstacle ? 0 : c == costmap::kFreeSpace ? 254 : search(c);
          if (loads[pixel[c]] != c) pixel[c] = search(c);
        }
        break;
    }
  }

  const int w = map.size_x(), h = map.size_y();
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(w) * h), alph(grey.size());
  for (int row = 0; row < h; ++row) {
    const int my = h - 1 - row;
    for (int x = 0; x < w; ++x) {
      const std::uint8_t c = map.cost(x, my);
      grey[static_cast<std::size_t>(row) * w + x] = pixel[c];
      alph[static_cast<std::size_t>(row) * w + x] = alpha[c];
    }
  }

  const fs::path image = map_image_path(yaml, o.mode);
  // Refused before anything is written: a YAML path that is the image's own (it would overwrite
  // it; a usage error), and a YAML or image path that exists and is not a regular file (a write
  // failure, as write_file_atomic reports it; the other file would be left alone).
  // Any image extension map_server reads is refused, not only this mode's own: `--out m.png` in
  // trinary mode wrote YAML text into m.png (and the image into m.pgm) until session 24.
  std::string ext = yaml.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const char* const kImageExtensions[] = {".pgm", ".png", ".ppm", ".pnm", ".pbm", ".bmp",
                                                 ".jpg", ".jpeg", ".gif", ".tif", ".tiff"};
  if (image == yaml || std::find(std::begin(kImageExtensions), std::end(kImageExtensions), ext) !=
                           std::end(kImageExtensions))
    throw std::invalid_argument(yaml.string() + ": the map YAML needs another extension than an image's (" +
                                yaml.extension().string() + "), e.g. .yaml");
  for (const fs::path& target : {yaml, image}) {
    if (exists_not_regular(target))
      throw std::runtime_error(target.string() + ": cannot write: it exists and is not a regular file");
  }
  std::string bytes;
  if (o.mode == MapMode::kScale) {
    std::vector<std::uint8_t> ga(grey.size() * 2);
    for (std::size_t i = 0; i < grey.size(); ++i) {
      ga[2 * i] = grey[i];
      ga[2 * i + 1] = alph[i];
    }
    png_image img;
    std::memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = static_cast<png_uint_32>(w);
    img.height = static_cast<png_uint_32>(h);
    img.format = PNG_FORMAT_GA;
    png_alloc_size_t size = 0;
    if (!png_image_write_to_memory(&img, nullptr, &size, 0, ga.data(), 0, nullptr)) {
      throw std::runtime_error(std::string("PNG encoding failed: ") + img.message);
    }
    bytes.resize(size);
    if (!png_image_write_to_memory(&img, bytes.data(), &size, 0, ga.data(), 0, nullptr)) {
      throw std::runtime_error(std::string("PNG encoding failed: ") + img.message);
    }
    bytes.resize(size);
  } else {
    bytes = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    bytes.append(reinterpret_cast<const char*>(grey.data()), grey.size());
  }
  write_file_atomic(image, bytes);

  std::ostringstream y;
  y << "image: " << image.filename().string() << "\n"
    << "mode: " << to_string(o.mode) << "\n"
    << "resolution: " << num(map.resolution()) << "\n"
    << "origin: [" << num(map.origin_x()) << ", " << num(map.origin_y()) << ", " << num(o.origin_yaw) << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << num(o.occupied_thresh) << "\n"
    << "free_thresh: " << num(o.free_thresh) << "\n";
  write_file_atomic(yaml, y.str());
}

}  // namespace proxnav::io
