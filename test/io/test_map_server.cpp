// map_server maps: a hand-made PGM with known counts, thresholds, negate, origin, scale and raw
// modes, PNG input, round trips, and malformed YAML/PGM with the expected location in the message.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::io {
namespace {

using proxnav::testing::TempDir;
using proxnav::testing::read_text;
using proxnav::testing::write_text;
namespace fs = std::filesystem;

fs::path data(const std::string& name) { return proxnav::testing::source_dir() / "test/data/maps" / name; }

struct Counts {
  int free = 0, occupied = 0, unknown = 0, other = 0;
};
Counts count(const costmap::Costmap2D& m) {
  Counts c;
  for (auto v : m.data()) {
    if (v == 0) ++c.free;
    else if (v == 254) ++c.occupied;
    else if (v == 255) ++c.unknown;
    else ++c.other;
  }
  return c;
}

std::string error_of(const fs::path& yaml) {
  try {
    load_map_server(yaml);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

/// Writes a map YAML + P2 image with one row of pixel values.
fs::path write_map(const TempDir& d, const std::string& extra, const std::string& pixels, int w) {
  write_text(d / "m.pgm", "P2\n" + std::to_string(w) + " 1\n255\n" + pixels + "\n");
  write_text(d / "m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n" + extra);
  return d / "m.yaml";
}

TEST(MapServer, HandMadePgmCountsAndOrientation) {
  for (const char* name : {"small.yaml", "small_p5.yaml"}) {
    const LoadedMap m = load_map_server_file(data(name));
    EXPECT_EQ(m.map.size_x(), 5);
    EXPECT_EQ(m.map.size_y(), 4);
    EXPECT_DOUBLE_EQ(m.map.resolution(), 0.1);
    EXPECT_DOUBLE_EQ(m.map.origin_x(), 1.0);
    EXPECT_DOUBLE_EQ(m.map.origin_y(), -2.0);
    const Counts c = count(m.map);
    EXPECT_EQ(c.free, 13);
    EXPECT_EQ(c.occupied, 4);
    EXPECT_EQ(c.unknown, 3);
    // First image row is the top of the map (y = 3).
    EXPECT_EQ(m.map.cost(4, 3), 254);
    EXPECT_EQ(m.map.cost(0, 0), 254);
    EXPECT_EQ(m.map.cost(1, 2), 255);
    EXPECT_EQ(m.map.cost(3, 0), 255);
    EXPECT_EQ(m.map.cost(0, 3), 0);
    // Origin: the centre of cell (4, 3) is at (1.45, -1.65).
    EXPECT_EQ(*m.map.cost_at(1.45, -1.65), 254);
  }
}

TEST(MapServer, TrinaryThresholdsAndNegate) {
  TempDir d;
  // v = 128: p = 127/255 = 0.498
  EXPECT_EQ(load_map_server(write_map(d, "", "0 128 205 254 255", 5)).data(),
            (std::vector<std::uint8_t>{254, 255, 255, 0, 0}));
  EXPECT_EQ(load_map_server(write_map(d, "occupied_thresh: 0.4\n", "128", 1)).cost(0, 0), 254);
  EXPECT_EQ(load_map_server(write_map(d, "free_thresh: 0.5\n", "128", 1)).cost(0, 0), 0);
  // Negate: p = v / 255, so black is free and white is occupied.
  EXPECT_EQ(load_map_server(write_map(d, "negate: 1\n", "0 128 205 254", 4)).data(),
            (std::vector<std::uint8_t>{0, 255, 254, 254}));
}

TEST(MapServer, ScaleAndRawModes) {
  TempDir d;
  // scale: q = rint(100 (p - 0.196) / 0.454); cost = (uint8)(254 q / 100)
  // v=200: p=0.216, q=4 -> 10; v=180: q=22 -> 55; v=128: q=67 -> 170; v=100: q=91 -> 231.
  EXPECT_EQ(load_map_server(write_map(d, "mode: scale\n", "0 100 128 180 200 254", 6)).data(),
            (std::vector<std::uint8_t>{254, 231, 170, 55, 10, 0}));
}

TEST(MapServer, RawModeReadsThePixelAsNav2sOccupancyValue) {
  TempDir d;
  // Nav2 map_io (raw): the pixel 0..100 is the OccupancyGrid value, anything above is unknown;
  // StaticLayer: 100 lethal, q below it floor(q/100 * 254). So black is free and Nav2
  // map_saver's occupied pixel (100) is a wall.
  EXPECT_EQ(load_map_server(write_map(d, "mode: raw\n", "0 7 50 99 100 101 254 255", 8)).data(),
            (std::vector<std::uint8_t>{0, 17, 127, 251, 254, 255, 255, 255}));
  // negate does not apply in raw mode (Nav2 ignores it there too).
  EXPECT_EQ(load_map_server(write_map(d, "mode: raw\nnegate: 1\n", "0 100", 2)).data(),
            (std::vector<std::uint8_t>{0, 254}));
}

TEST(MapServer, RoundTripTrinaryScaleRaw) {
  TempDir d;
  const costmap::Costmap2D orig = load_map_server(data("small.yaml"));
  save_map_server(orig, d / "out.yaml");
  const LoadedMap back = load_map_server_file(d / "out.yaml");
  EXPECT_EQ(back.map.data(), orig.data());
  EXPECT_TRUE(back.map.same_geometry(orig));
  EXPECT_EQ(back.meta.mode, MapMode::kTrinary);
  // The image holds Nav2's values: black, white 254, grey 205.
  const std::string pgm = proxnav::testing::read_text(d / "out.pgm");
  EXPECT_EQ(pgm.substr(0, 11), "P5\n5 4\n255\n");
  EXPECT_EQ(static_cast<unsigned char>(pgm[11]), 254);
  EXPECT_EQ(static_cast<unsigned char>(pgm[15]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pgm[17]), 205);

  // A graded grid with an odd origin and resolution, in scale (PNG) and raw (PGM) modes.
  costmap::Costmap2D graded(7, 3, 0.037, -1.1, 0.3, 0);
  const std::uint8_t vals[] = {0, 10, 55, 121, 170, 231, 254, 255};
  for (int i = 0; i < 21; ++i) graded.data()[i] = vals[i % 8];
  SaveOptions scale;
  scale.mode = MapMode::kScale;
  save_map_server(graded, d / "scale.yaml", scale);
  EXPECT_TRUE(fs::exists(d / "scale.png"));
  const LoadedMap s = load_map_server_file(d / "scale.yaml");
  EXPECT_EQ(s.map.data(), graded.data());
  EXPECT_TRUE(s.map.same_geometry(graded));
  SaveOptions raw;
  raw.mode = MapMode::kRaw;
  for (int i = 0; i < 21; ++i) graded.data()[i] = static_cast<std::uint8_t>(i * 12);
  graded.data()[19] = 254;
  graded.data()[20] = 255;
  save_map_server(graded, d / "raw.yaml", raw);
  // Raw holds 101 levels (OccupancyGrid 0..100): every cost comes back within one; free, lethal
  // and unknown exactly, written as Nav2's map_saver writes them (0, 100, 255).
  const auto back_raw = load_map_server(d / "raw.yaml").data();
  for (int i = 0; i < 21; ++i) EXPECT_LE(std::abs(back_raw[i] - graded.data()[i]), 1) << i;
  EXPECT_EQ(back_raw[0], 0);
  EXPECT_EQ(back_raw[19], 254);
  EXPECT_EQ(back_raw[20], 255);
  const std::string raw_pgm = read_text(d / "raw.pgm");
  ASSERT_EQ(raw_pgm.substr(0, 11), "P5\n7 3\n255\n");
  // Image row 0 is the map's top row (cells 14..20): 168 -> 66, 180 -> 71, ..., 254 -> 100, 255.
  EXPECT_EQ(static_cast<unsigned char>(raw_pgm[11 + 5]), 100);
  EXPECT_EQ(static_cast<unsigned char>(raw_pgm[11 + 6]), 255);
  EXPECT_EQ(static_cast<unsigned char>(raw_pgm[11 + 7 * 2]), 0);  // cell 0 (bottom row)
}

TEST(MapServer, PngInput) {
  TempDir d;
  // Save a trinary map as scale (PNG with alpha), then load the PNG in trinary mode.
  costmap::Costmap2D m(3, 2, 0.1, 0, 0, 0);
  m.set_cost(0, 0, 254);
  m.set_cost(2, 1, 255);
  SaveOptions so;
  so.mode = MapMode::kScale;
  save_map_server(m, d / "p.yaml", so);
  EXPECT_EQ(load_map_server(d / "p.yaml").data(), m.data());
  write_text(d / "q.yaml", "image: p.png\nresolution: 0.1\norigin: [0, 0, 0]\nmode: trinary\n");
  const costmap::Costmap2D t = load_map_server(d / "q.yaml");
  EXPECT_EQ(t.cost(0, 0), 254);
  EXPECT_EQ(t.cost(2, 1), 255);  // grey 205 pixel (alpha is ignored in trinary mode)
  EXPECT_EQ(t.cost(1, 0), 0);
}

TEST(MapServer, MalformedYaml) {
  TempDir d;
  write_text(d / "ok.pgm", "P2\n1 1\n255\n0\n");
  auto yaml = [&](const std::string& text) {
    write_text(d / "m.yaml", text);
    return error_of(d / "m.yaml");
  };
  const std::string f = (d / "m.yaml").string();
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n"),
            f + ":2:13: 'resolution': expected a number from 0.001 to 100 [m/cell]");
  // Cells of 1 µm made the layers' kernels ask for terabytes (std::bad_alloc); 1e300 m is no map.
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.000001\norigin: [0, 0, 0]\n"),
            f + ":2:13: 'resolution': expected a number from 0.001 to 100 [m/cell]");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 1e300\norigin: [0, 0, 0]\n"),
            f + ":2:13: 'resolution': expected a number from 0.001 to 100 [m/cell]");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: .nan\norigin: [0, 0, 0]\n"),
            f + ":2:13: 'resolution': expected a finite number");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0]\n"),
            f + ":3:9: 'origin': expected a list of 3 numbers [x, y, yaw]");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, zero, 0]\n"),
            f + ":3:13: 'origin[1]': expected a number, found 'zero'");
  // Until session 24 an origin of 1e308 loaded, and render --costs printed its centres as inf.
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [1e308, 0, 0]\n"),
            f + ":3:10: 'origin[0]': expected a number within ±1e9 m, got 1e+308");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, -2e9, 0]\n"),
            f + ":3:13: 'origin[1]': expected a number within ±1e9 m, got -2e+09");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [-1e9, 5e8, 0]\n"), "no error");  // UTM-sized: fine
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n"),
            f + ":4:18: 'occupied_thresh': expected a number in [0, 1]");
  // Equal thresholds passed in trinary mode, against the message, and save_map_server refused
  // the loaded map; the error had no line.
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.5\nfree_thresh: 0.5\n"),
            f + ":5:14: 'free_thresh': expected free_thresh < occupied_thresh (0.5 >= 0.5)");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.1\n"),
            f + ":4:18: 'occupied_thresh': expected free_thresh < occupied_thresh (0.196 >= 0.1)");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n"),
            f + ":4:7: 'mode': expected trinary, scale or raw (any case), found 'fancy'");
  EXPECT_EQ(yaml("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            f + ":1:8: 'image': file '" + (d / "missing.pgm").string() + "' not found");
  // A directory is named as one (it was "not found"); a device goes on to the bounded reader.
  EXPECT_EQ(yaml("image: .\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            f + ":1:8: 'image': file '" + (d / ".").string() + "' is a directory");
  EXPECT_EQ(yaml("resolution: 0.05\norigin: [0, 0, 0]\n"),
            f + ": image: missing required key (the PGM/PNG file name)");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nressolution: 1\n"),
            f + ":4:1: unknown key 'ressolution' (expected image, resolution, origin, negate, "
                "occupied_thresh, free_thresh, mode)");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n").substr(0, f.size() + 3),
            f + ":3:");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: maybe\n"),
            f + ":4:9: 'negate': expected an integer (0 false, any other true), true or false");
  EXPECT_EQ(error_of(d / "nope.yaml"), (d / "nope.yaml").string() + ": cannot open map YAML file: No such file or directory");
  // A value left empty is placed after its key's ':' (it was at the next line's key, as yaml-cpp
  // marks the null), as the scenario and mission loaders place it.
  EXPECT_EQ(yaml("image: ok.pgm\nresolution:\norigin: [0, 0, 0]\n"), f + ":2:12: 'resolution': expected a number");
  EXPECT_EQ(yaml("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate:   # none\n\n"),
            f + ":4:8: 'negate': expected an integer (0 false, any other true), true or false");
  EXPECT_EQ(yaml("image:\nresolution: 0.05\norigin: [0, 0, 0]\n"), f + ":1:7: 'image': expected a file name");
}

TEST(MapServer, MalformedPgm) {
  TempDir d;
  write_text(d / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  const std::string img = (d / "m.pgm").string();
  auto pgm = [&](const std::string& bytes) {
    write_text(d / "m.pgm", bytes);
    return error_of(d / "m.yaml");
  };
  EXPECT_EQ(pgm("P5\n4 x\n255\n"),
            img + ":2:3: expected image height (a non-negative integer) at byte 5, found 'x'");
  EXPECT_EQ(pgm("P5\n# comment\n4"), img + ":3:2: unexpected end of file at byte 14: expected image height");
  EXPECT_EQ(pgm("P5\n4 2\n255\nabc"),
            img + ": truncated PGM pixel data: expected 8 bytes from byte offset 11, found 3");
  // A CRLF header loaded with every pixel shifted by one (the '\n' read as the first pixel).
  EXPECT_EQ(pgm("P5\r\n2 1\r\n255\r\nab"),
            img + ": 1 byte(s) after the 2 bytes of PGM pixel data from byte offset 13 (a CRLF after the "
                  "maximum grey value? exactly one whitespace byte may end the header)");
  EXPECT_EQ(pgm("P5\n30000 2\n255\n"), img + ":2:1: image width out of range: expected 1..20000, found 30000");
  EXPECT_EQ(pgm("P5\n20000 20000\n255\n"),
            img + ":2:7: image 20000x20000 exceeds the size limit (20000 per side, 100000000 cells)");
  EXPECT_EQ(pgm("P5\n0 2\n255\n"), img + ":2:1: image width out of range: expected 1..20000, found 0");
  EXPECT_EQ(pgm("P2\n2 1\n100\n5 101\n"), img + ":4:3: pixel value out of range: expected 0..100, found 101");
  // Values beyond width x height were ignored (P5 refused them): the header was misread.
  EXPECT_EQ(pgm("P2 2 2 255\n0 0 0\n0 0 0\n"),
            img + ":3:3: more pixel values than the header's 4 (width x height): the first extra one is here");
  EXPECT_EQ(pgm("P2 2 2 255\n0 0\n0 0\n# a comment at the end\n"), "no error");
  // A P2 header claiming 10^8 pixels with 3 given: refused before allocating the image.
  EXPECT_EQ(pgm("P2\n20000 5000\n255\n0 0 0\n"),
            img + ": truncated PGM pixel data: 100000000 pixel values need at least 200000000 bytes from byte "
                  "offset 17, found 7");
  EXPECT_EQ(pgm("GIF89a"), img + ":1:1: unsupported image format: expected a PGM (P5 or P2) or PNG file");
  EXPECT_EQ(pgm(""), img + ":1:1: unsupported image format: expected a PGM (P5 or P2) or PNG file");
  EXPECT_EQ(pgm("\x89PNG\r\n\x1a\ngarbage").substr(0, img.size() + 15), img + ": invalid PNG: ");
}

TEST(MapServer, FromMemoryMatchesTheFileLoader) {
  const std::string yaml = read_text(data("small.yaml"));
  const LoadedMap file = load_map_server_file(data("small.yaml"));
  const LoadedMap mem = parse_map_server(yaml, "mem.yaml", read_text(data("small.pgm")), data(""));
  EXPECT_EQ(mem.map.data(), file.map.data());
  EXPECT_EQ(mem.map.size_x(), 5);
  EXPECT_DOUBLE_EQ(mem.map.origin_y(), -2.0);
  EXPECT_EQ(mem.meta.image, data("small.pgm"));
  auto error = [](const std::string& y, const std::string& img) {
    try {
      parse_map_server(y, "mem.yaml", img, "dir");
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\n", "P2\n1 1\n255\n0\n"),
            "mem.yaml:3:9: 'origin': expected a list of 3 numbers [x, y, yaw]");
  EXPECT_EQ(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", "P5\n2 1\n255\n\x01"),
            "dir/m.pgm: truncated PGM pixel data: expected 2 bytes from byte offset 11, found 1");
  EXPECT_EQ(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", "P"),
            "dir/m.pgm:1:1: unsupported image format: expected a PGM (P5 or P2) or PNG file");
}

TEST(MapServer, SixteenBitPgmIsScaled) {
  TempDir d;
  write_text(d / "m.pgm", std::string("P5\n2 1\n65535\n\xff\xff\x00\x00", 17));
  write_text(d / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_EQ(load_map_server(d / "m.yaml").data(), (std::vector<std::uint8_t>{0, 254}));
  // Thresholded at 16 bits, not after rounding to 8: 52700 / 65535 leaves occupancy 0.19585,
  // free (below 0.196); rounded to 8 bits (205) it would be unknown.
  write_text(d / "m.pgm", std::string("P5\n1 1\n65535\n\xcd\xdc", 15));
  EXPECT_EQ(load_map_server(d / "m.yaml").cost(0, 0), 0);
}

namespace {
void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((v >> s) & 0xff);
}
void chunk(std::string& png, const std::string& type, const std::string& body) {
  put32(png, static_cast<std::uint32_t>(body.size()));
  const std::string tb = type + body;
  png += tb;
  put32(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(tb.data()), static_cast<uInt>(tb.size()))));
}
/// A PNG of one row: colour type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; `samples` big-endian
/// values of `depth` (8 or 16) bits; `extra` chunks (type, body) before the image data.
std::string make_png(int width, int colour_type, int depth, const std::vector<std::uint32_t>& samples,
                     const std::vector<std::pair<std::string, std::string>>& extra = {}) {
  std::string png("\x89PNG\r\n\x1a\n", 8), ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, 1);
  ihdr += static_cast<char>(depth);
  ihdr += static_cast<char>(colour_type);
  ihdr += std::string(3, '\0');
  chunk(png, "IHDR", ihdr);
  for (const auto& [type, body] : extra) chunk(png, type, body);
  std::string row(1, '\0');  // filter: none
  for (auto v : samples) {
    if (depth == 16) row += static_cast<char>(v >> 8);
    row += static_cast<char>(v & 0xff);
  }
  uLongf size = compressBound(static_cast<uLong>(row.size()));
  std::string z(size, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(row.data()),
           static_cast<uLong>(row.size()));
  z.resize(size);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  return png;
}
std::vector<std::uint8_t> png_costs(const std::string& png, const std::string& extra_yaml = "") {
  TempDir d;
  write_text(d / "m.png", png);
  write_text(d / "m.yaml", "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n" + extra_yaml);
  return load_map_server(d / "m.yaml").data();
}
}  // namespace

TEST(MapServer, PngSamplesAreReadAsStoredLikeNav2) {
  // 16 bits: 205 * 257 is Nav2's unknown grey; 19660 (occupancy 0.70) occupied; no gamma.
  EXPECT_EQ(png_costs(make_png(4, 0, 16, {205 * 257, 19660, 65535, 0})),
            (std::vector<std::uint8_t>{255, 254, 0, 254}));
  // A gAMA chunk (here gamma 1.0) changes nothing: 77 stays occupancy 0.698, occupied.
  std::string gamma;
  put32(gamma, 100000);
  EXPECT_EQ(png_costs(make_png(1, 0, 8, {77}), ""), (std::vector<std::uint8_t>{254}));
  EXPECT_EQ(png_costs(make_png(1, 0, 8, {77}, {{"gAMA", gamma}})), (std::vector<std::uint8_t>{254}));
  // Colour: the exact mean of the channels, (90 + 89 + 89) / 3 = 89.33 -> occupancy 0.6497,
  // below 0.65: unknown (an integer mean of 89 would make it occupied).
  EXPECT_EQ(png_costs(make_png(1, 2, 8, {90, 89, 89})), (std::vector<std::uint8_t>{255}));
}

TEST(MapServer, PaletteImagesAreReadAndAnIndexBeyondThePaletteIsRefused) {
  const std::string palette("\xff\xff\xff\x00\x00\x00", 6);  // white, black
  EXPECT_EQ(png_costs(make_png(3, 3, 8, {0, 1, 0}, {{"PLTE", palette}})), (std::vector<std::uint8_t>{0, 254, 0}));
  // 1 bit per index (0b010 packed into one byte), and tRNS: index 1 fully transparent, so
  // unknown in scale mode; in trinary its alpha joins the mean, (0 + 0 + 0 + 0) / 4: occupied.
  const std::vector<std::pair<std::string, std::string>> with_trns{{"PLTE", palette}, {"tRNS", std::string("\xff\x00", 2)}};
  EXPECT_EQ(png_costs(make_png(3, 3, 1, {0x40}, with_trns), "mode: scale\n"), (std::vector<std::uint8_t>{0, 255, 0}));
  EXPECT_EQ(png_costs(make_png(3, 3, 1, {0x40}, with_trns)), (std::vector<std::uint8_t>{0, 254, 0}));
  // Index 5 of a 2-entry palette: libpng draws it black, an occupied cell nobody drew.
  TempDir d;
  write_text(d / "m.png", make_png(3, 3, 8, {0, 5, 1}, {{"PLTE", palette}}));
  write_text(d / "m.yaml", "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  try {
    load_map_server(d / "m.yaml");
    ADD_FAILURE() << "an index beyond the palette loaded";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.message(), "invalid PNG: palette index 5 (pixel 1, 0) is beyond its 2 palette entries");
  }
}

TEST(MapServer, AlphaIsAveragedInUnderTrinaryAndMakesScaleUnknown) {
  // Nav2 map_io, trinary: alpha joins the mean as a fourth channel. Opaque grey 205 ->
  // (3 * 205 + 255) / 4 = 217.5, occupancy 0.147: free; transparent white -> 191.25,
  // occupancy 0.25: unknown; opaque black -> 63.75, occupancy 0.75: occupied.
  const std::string rgba = make_png(3, 6, 8, {205, 205, 205, 255, 255, 255, 255, 0, 0, 0, 0, 255});
  EXPECT_EQ(png_costs(rgba), (std::vector<std::uint8_t>{0, 255, 254}));
  // Grey + alpha the same way.
  EXPECT_EQ(png_costs(make_png(2, 4, 8, {205, 255, 255, 0})), (std::vector<std::uint8_t>{0, 255}));
  // Scale: colours alone; a pixel that is not opaque is unknown. 205: occupancy 0.196, q 0.
  EXPECT_EQ(png_costs(rgba, "mode: scale\n"), (std::vector<std::uint8_t>{0, 255, 254}));
  EXPECT_EQ(png_costs(make_png(1, 6, 8, {0, 0, 0, 254}), "mode: scale\n"), (std::vector<std::uint8_t>{255}));
}

TEST(MapServer, ThresholdsCompareNav2sOccupancyExactly) {
  TempDir d;
  // Pixel 204: Nav2 computes 1.0 - 0.8 = 0.19999999999999996 < 0.2, free.
  EXPECT_EQ(load_map_server(write_map(d, "free_thresh: 0.2\n", "204", 1)).cost(0, 0), 0);
}

// Nav2's map_io lower-cases `mode` and reads `negate` as an integer (any non-zero value is
// true); `mode: Trinary` and `negate: 2` were refused. A second YAML document was ignored.
TEST(MapServer, ModeAnyCaseNegateIntegerAndOneDocument) {
  TempDir d;
  const std::vector<std::uint8_t> plain = {254, 255, 255, 0};  // pixels 0 128 205 254, trinary
  const std::vector<std::uint8_t> negated = {0, 255, 254, 254};
  EXPECT_EQ(load_map_server(write_map(d, "mode: Trinary\n", "0 128 205 254", 4)).data(), plain);
  EXPECT_EQ(load_map_server(write_map(d, "mode: SCALE\n", "0 254", 2)).data(), (std::vector<std::uint8_t>{254, 0}));
  EXPECT_EQ(load_map_server_file(write_map(d, "mode: Raw\n", "0", 1)).meta.mode, MapMode::kRaw);
  EXPECT_EQ(load_map_server(write_map(d, "negate: 2\n", "0 128 205 254", 4)).data(), negated);
  EXPECT_EQ(load_map_server(write_map(d, "negate: -1\n", "0 128 205 254", 4)).data(), negated);
  EXPECT_EQ(load_map_server(write_map(d, "negate: true\n", "0 128 205 254", 4)).data(), negated);
  EXPECT_EQ(load_map_server(write_map(d, "negate: 0\n", "0 128 205 254", 4)).data(), plain);
  EXPECT_EQ(load_map_server(write_map(d, "negate: false\n", "0 128 205 254", 4)).data(), plain);
  const fs::path m = d / "m.yaml";
  EXPECT_EQ(error_of(write_map(d, "negate: 0.5\n", "0", 1)),
            m.string() + ":4:9: 'negate': expected an integer (0 false, any other true), true or false");
  EXPECT_EQ(error_of(write_map(d, "---\nimage: x.pgm\n", "0", 1)),
            m.string() + ":4:1: a second YAML document (a map YAML holds one; the first would be read and this "
                         "one ignored)");
  // Also when the second document does not parse. An empty one (a file that ends with `---`)
  // has nothing to ignore and loads (until session 23 it was refused).
  EXPECT_EQ(error_of(write_map(d, "--- \n  [broken\n", "0", 1)).substr(0, m.string().size() + 25),
            m.string() + ":4:1: a second YAML docum");
  EXPECT_EQ(error_of(write_map(d, "---\n", "0", 1)), "no error");
  // A first `---` and a closing `...` are one document.
  write_text(d / "one.yaml", "---\nimage: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n...\n");
  EXPECT_EQ(load_map_server(d / "one.yaml").size_x(), 1);
}

}  // namespace
}  // namespace proxnav::io
