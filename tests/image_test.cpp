#include "renderer/image.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

// libstb's deflate encoder (see renderer/image.cpp), to build an interlaced test file.
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len,
                                             int quality);

namespace bumplab {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed (permissions restored first) afterwards.
class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = fs::temp_directory_path() / ("bumplab_image_test_" + std::to_string(::getpid()) +
                                             "_" + std::to_string(counter++));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& name) const { return path_ / name; }

private:
    fs::path path_;
};

// The message of the ImageError loadPng throws, or "" if it loads.
std::string loadError(const fs::path& path, int maxDimension = 8192) {
    try {
        loadPng(path, maxDimension);
    } catch (const ImageError& e) {
        return e.what();
    }
    return "";
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

// A plausible sample value for pixel (x, y) channel c that hits both ends of the range.
int sample(int x, int y, int c, int maxValue) {
    if ((x + y + c) % 5 == 0) return maxValue;
    if ((x + 2 * y + c) % 7 == 0) return 0;
    return (x * 7919 + y * 104729 + c * 1299709) % (maxValue + 1);
}

std::string be16(int v) {
    return {static_cast<char>(v >> 8), static_cast<char>(v & 0xFF)};
}

// A valid 8-bit grey PNG of the given size, made by the project's own encoder.
std::string greyPng(int w, int h) {
    std::string rows;
    for (int i = 0; i < w * h; ++i) rows += static_cast<char>(i * 37);
    return encodePng(w, h, 8, PngColorType::Grey, rows);
}

// `png` with its IHDR data replaced (the CRC recomputed), to make valid-looking lying headers.
std::string withIhdr(const std::string& png, std::uint32_t w, std::uint32_t h, int depth,
                     int colorType) {
    std::string data;
    for (std::uint32_t v : {w, h})
        for (int shift = 24; shift >= 0; shift -= 8) data += static_cast<char>((v >> shift) & 0xFF);
    data += {static_cast<char>(depth), static_cast<char>(colorType), 0, 0, 0};
    return png.substr(0, 8) + pngChunk("IHDR", data) + png.substr(8 + 25);
}

TEST(ImageTest, RoundTrips8BitExactly) {
    TempDir dir;
    for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {17, 2}, {64, 64}})
        for (int channels = 1; channels <= 4; ++channels) {
            std::vector<std::uint8_t> data;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    for (int c = 0; c < channels; ++c)
                        data.push_back(static_cast<std::uint8_t>(sample(x, y, c, 255)));
            const fs::path path = dir / "rt8.png";
            savePng8(path, w, h, channels, data.data());
            const Image img = loadPng(path);
            ASSERT_EQ(img.width, w);
            ASSERT_EQ(img.height, h);
            ASSERT_EQ(img.channels, channels);
            EXPECT_EQ(img.bitDepth, 8);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    for (int c = 0; c < channels; ++c)
                        ASSERT_EQ(img.at(x, y, c), sample(x, y, c, 255) / 255.0f)
                            << w << "x" << h << " c" << c;
        }
}

TEST(ImageTest, RoundTrips16BitExactly) {
    TempDir dir;
    for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {17, 2}, {64, 64}})
        for (int channels = 1; channels <= 4; ++channels) {
            std::vector<std::uint16_t> data;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    for (int c = 0; c < channels; ++c)
                        data.push_back(static_cast<std::uint16_t>(sample(x, y, c, 65535)));
            const fs::path path = dir / "rt16.png";
            savePng16(path, w, h, channels, data.data());
            const Image img = loadPng(path);
            ASSERT_EQ(img.width, w);
            ASSERT_EQ(img.height, h);
            ASSERT_EQ(img.channels, channels);
            EXPECT_EQ(img.bitDepth, 16);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    for (int c = 0; c < channels; ++c)
                        ASSERT_EQ(img.at(x, y, c), sample(x, y, c, 65535) / 65535.0f)
                            << w << "x" << h << " c" << c;
        }
}

TEST(ImageTest, LoadsPalettedImages) {
    TempDir dir;
    const std::string palette = pngChunk("PLTE", std::string("\xFF\x00\x00"
                                                             "\x00\x80\x00"
                                                             "\x10\x20\xFF",
                                                             9));
    // 3x2 pixels, 8-bit indices.
    const std::string rows(
        "\x00\x01\x02"
        "\x02\x01\x00",
        6);
    test::writeFile(dir / "pal8.png", encodePng(3, 2, 8, PngColorType::Palette, rows, palette));
    const Image img = loadPng(dir / "pal8.png");
    ASSERT_EQ(img.channels, 3);
    EXPECT_EQ(img.bitDepth, 8);
    EXPECT_EQ(img.at(0, 0, 0), 1.0f);
    EXPECT_EQ(img.at(1, 0, 1), 128 / 255.0f);
    EXPECT_EQ(img.at(2, 0, 2), 1.0f);
    EXPECT_EQ(img.at(0, 1, 1), 32 / 255.0f);

    // 2-bit indices packed MSB first (5 pixels = 10 bits = 2 bytes per row), with a tRNS chunk
    // that makes entry 1 half transparent: the decoder must add an alpha channel.
    const std::string palette4 = pngChunk("PLTE", std::string("\xFF\x00\x00"
                                                              "\x00\x80\x00"
                                                              "\x10\x20\xFF"
                                                              "\x40\x50\x60",
                                                              12));
    const std::string trns = pngChunk("tRNS", std::string("\xFF\x80", 2));
    const std::string packed(
        "\x1B\x00"
        "\xE4\x40",
        4);  // row 0: 0,1,2,3,0   row 1: 3,2,1,0,1
    test::writeFile(dir / "pal2.png",
               encodePng(5, 2, 2, PngColorType::Palette, packed, palette4 + trns));
    const Image small = loadPng(dir / "pal2.png");
    ASSERT_EQ(small.channels, 4);
    EXPECT_EQ(small.at(0, 0, 0), 1.0f);  // index 0: red, opaque
    EXPECT_EQ(small.at(0, 0, 3), 1.0f);
    EXPECT_EQ(small.at(1, 0, 3), 128 / 255.0f);   // index 1: alpha from tRNS
    EXPECT_EQ(small.at(2, 1, 1), 128 / 255.0f);   // row 1, x 2 is index 1: green 0x80
    EXPECT_EQ(small.at(2, 0, 3), 1.0f);           // index 2 has no tRNS entry: opaque
    EXPECT_EQ(small.at(0, 1, 2), 0x60 / 255.0f);  // row 1, x 0 is index 3
}

TEST(ImageTest, LoadsGreyAndGreyAlphaImages) {
    TempDir dir;
    test::writeFile(dir / "grey1.png",
               encodePng(10, 1, 1, PngColorType::Grey, std::string("\xA5\xC0", 2)));
    const Image bits = loadPng(dir / "grey1.png");
    ASSERT_EQ(bits.channels, 1);
    EXPECT_EQ(bits.bitDepth, 8);
    const int expected[10] = {1, 0, 1, 0, 0, 1, 0, 1, 1, 1};
    for (int x = 0; x < 10; ++x) EXPECT_EQ(bits.at(x, 0, 0), static_cast<float>(expected[x])) << x;

    test::writeFile(dir / "ga8.png",
               encodePng(2, 1, 8, PngColorType::GreyAlpha, std::string("\x10\x20\x30\x40", 4)));
    const Image ga = loadPng(dir / "ga8.png");
    ASSERT_EQ(ga.channels, 2);
    EXPECT_EQ(ga.at(1, 0, 0), 0x30 / 255.0f);
    EXPECT_EQ(ga.at(1, 0, 1), 0x40 / 255.0f);

    test::writeFile(dir / "ga16.png",
               encodePng(1, 1, 16, PngColorType::GreyAlpha, be16(1) + be16(65534)));
    const Image ga16 = loadPng(dir / "ga16.png");
    ASSERT_EQ(ga16.channels, 2);
    EXPECT_EQ(ga16.bitDepth, 16);
    EXPECT_EQ(ga16.at(0, 0, 0), 1 / 65535.0f);
    EXPECT_EQ(ga16.at(0, 0, 1), 65534 / 65535.0f);

    // Grey with a tRNS key colour also gains an alpha channel.
    test::writeFile(dir / "greykey.png",
               encodePng(2, 1, 8, PngColorType::Grey, std::string("\x07\x09", 2),
                         pngChunk("tRNS", be16(7))));
    const Image key = loadPng(dir / "greykey.png");
    ASSERT_EQ(key.channels, 2);
    EXPECT_EQ(key.at(0, 0, 1), 0.0f);
    EXPECT_EQ(key.at(1, 0, 1), 1.0f);
}

// An Adam7-interlaced 8-bit grey PNG of sample(x, y, 0, 255) (PNG spec §8.2), unfiltered.
std::string interlacedGreyPng(int w, int h) {
    static constexpr int kStart[7][2] = {{0, 0}, {4, 0}, {0, 4}, {2, 0}, {0, 2}, {1, 0}, {0, 1}};
    static constexpr int kStep[7][2] = {{8, 8}, {8, 8}, {4, 8}, {4, 4}, {2, 4}, {2, 2}, {1, 2}};
    std::string raw;
    for (int p = 0; p < 7; ++p) {
        if (kStart[p][0] >= w) continue;  // an empty pass stores no rows at all
        for (int y = kStart[p][1]; y < h; y += kStep[p][1]) {
            raw += '\0';
            for (int x = kStart[p][0]; x < w; x += kStep[p][0])
                raw += static_cast<char>(sample(x, y, 0, 255));
        }
    }
    int len = 0;
    unsigned char* z = stbi_zlib_compress(reinterpret_cast<unsigned char*>(raw.data()),
                                          static_cast<int>(raw.size()), &len, 8);
    const std::string idat(reinterpret_cast<const char*>(z), len);
    std::free(z);
    std::string ihdr = greyPng(w, h).substr(16, 13);
    ihdr[12] = 1;  // interlace method: Adam7
    return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) + pngChunk("IDAT", idat) +
           pngChunk("IEND", "");
}

TEST(ImageTest, LoadsInterlacedImages) {
    TempDir dir;
    for (auto [w, h] : {std::pair{1, 1}, {7, 5}, {3, 9}, {33, 17}}) {
        test::writeFile(dir / "adam7.png", interlacedGreyPng(w, h));
        const Image img = loadPng(dir / "adam7.png");
        ASSERT_EQ(img.width, w);
        ASSERT_EQ(img.height, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                ASSERT_EQ(img.at(x, y, 0), sample(x, y, 0, 255) / 255.0f) << w << "x" << h;
    }
}

TEST(ImageTest, SkipsAncillaryChunksAndTrailingBytes) {
    TempDir dir;
    const std::string png =
        encodePng(2, 2, 8, PngColorType::Grey, std::string("\x01\x02\x03\x04", 4),
                  pngChunk("tEXt", std::string("Comment\0bumplab", 15)));
    test::writeFile(dir / "extra.png", png + "trailing garbage");
    EXPECT_EQ(loadPng(dir / "extra.png").at(1, 1, 0), 4 / 255.0f);
}

TEST(ImageTest, MaxDimensionIsInclusive) {
    TempDir dir;
    test::writeFile(dir / "wide.png", greyPng(20, 10));
    EXPECT_EQ(loadPng(dir / "wide.png", 20).width, 20);
    const std::string message = loadError(dir / "wide.png", 19);
    EXPECT_NE(message.find("20x10 pixels, larger than the limit of 19"), std::string::npos)
        << message;
}

TEST(ImageTest, RefusesBadFilesWithClearReasons) {
    TempDir dir;
    const std::string good = greyPng(40, 30);
    std::string badCrc = good;
    badCrc[badCrc.size() - 20] ^= 0x01;  // inside the IDAT data
    std::string withUnknownCritical = good.substr(0, 33) + pngChunk("BLAH", "x") + good.substr(33);
    // A 16x16 header over the zlib stream of a 2048x2048 image: a decompression bomb.
    const std::string bomb = withIhdr(
        encodePng(2048, 2048, 8, PngColorType::Grey, std::string(2048 * 2048, '\0')), 16, 16, 8, 0);

    struct Case {
        const char* name;
        std::string bytes;
        const char* expected;
    };
    const Case cases[] = {
        {"empty", "", "empty file"},
        {"signature_only_part", good.substr(0, 5), "truncated PNG (file is 5 bytes"},
        {"truncated_idat", good.substr(0, good.size() - 20),
         "truncated PNG (IDAT chunk ends at byte"},
        {"no_iend", good.substr(0, good.size() - 12), "truncated PNG (no IEND chunk"},
        {"bad_crc", badCrc, "bad CRC in IDAT chunk at byte 33"},
        {"jpeg", std::string("\xFF\xD8\xFF\xE0\x00\x10JFIF\x00\x01", 12),
         "not a PNG file (found the signature of a JPEG image: FF D8 FF E0"},
        {"lfs_pointer", "version https://git-lfs.github.com/spec/v1\noid sha256:0\n",
         "Git LFS pointer"},
        {"text", "hello, world", "no known image signature"},
        {"crlf_damaged", "\x89PNG\n\x1a\n" + good.substr(8), "damaged PNG signature"},
        {"huge_header", withIhdr(good, 100000, 100000, 8, 0),
         "100000x100000 pixels, larger than the limit of 8192"},
        {"zero_width", withIhdr(good, 0, 30, 8, 0), "invalid IHDR size 0x30"},
        {"bad_depth", withIhdr(good, 40, 30, 4, 2), "bit depth 4 with colour type 2"},
        {"paletted_without_plte", withIhdr(good, 40, 30, 8, 3), "without a PLTE chunk"},
        {"unknown_critical", withUnknownCritical, "unknown critical chunk BLAH"},
        {"bomb", bomb, "inflates to more than the 272 bytes its header implies"},
        {"short_data", withIhdr(good, 40, 60, 8, 0),
         "truncated PNG (image data inflates to 1230 of 2460 bytes)"},
        {"no_idat", good.substr(0, 33) + pngChunk("IEND", ""), "no IDAT chunk"},
    };
    for (const Case& c : cases) {
        const fs::path path = dir / (std::string(c.name) + ".png");
        test::writeFile(path, c.bytes);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = loadError(path);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_TRUE(startsWith(message, path.string() + ": ")) << c.name << ": " << message;
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
        EXPECT_LT(seconds, 1.0) << c.name << " must fail fast";
    }
}

TEST(ImageTest, RefusesMissingFilesDirectoriesAndHugeFiles) {
    TempDir dir;
    EXPECT_EQ(loadError(dir / "missing.png"), (dir / "missing.png").string() + ": no such file");
    EXPECT_EQ(loadError(dir.path()), dir.path().string() + ": is a directory, not a PNG file");

    // A sparse 300 MiB file costs no disk; it must be refused from its size, unread.
    const fs::path huge = dir / "huge.png";
    test::writeFile(huge, greyPng(4, 4));
    fs::resize_file(huge, 300u << 20);
    const std::string message = loadError(huge);
    EXPECT_NE(message.find("larger than the 256 MiB limit"), std::string::npos) << message;
}

// Root reads mode-000 files, so the load runs in a child that is not root (as root: uid 65534).
TEST(ImageTest, RefusesUnreadableFile) {
    TempDir dir;
    fs::permissions(dir.path(), fs::perms(0755));  // the unprivileged child must reach the file
    test::writeFile(dir / "locked.png", greyPng(4, 4));
    test::writeFile(dir / "open.png", greyPng(4, 4));
    fs::permissions(dir / "locked.png", fs::perms::none);
    fs::permissions(dir / "open.png", fs::perms(0644));
    const std::string message = test::inRestrictedChild({.unprivileged = true}, [&] {
        // The readable twin must load in the same child: only the permissions differ.
        const std::string control = loadError(dir / "open.png");
        return control.empty() ? loadError(dir / "locked.png") : "control failed: " + control;
    });
    EXPECT_TRUE(startsWith(message, (dir / "locked.png").string() + ": ")) << message;
    EXPECT_NE(message.find("cannot open: Permission denied"), std::string::npos) << message;
}

// --- Atomic writes ---------------------------------------------------------------------------

// Exactly the named files, no leftover temporaries.
std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string writeError(const fs::path& path, std::string_view bytes) {
    try {
        writeFileAtomically(path, bytes);
    } catch (const ImageError& e) {
        return e.what();
    }
    return "";
}

TEST(AtomicWriteTest, ReplacesTheFileAndLeavesNoTemporary) {
    TempDir dir;
    writeFileAtomically(dir / "out.txt", "first");
    writeFileAtomically(dir / "out.txt", "second");
    EXPECT_EQ(test::readFile(dir / "out.txt"), "second");
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicWriteTest, FailsCleanlyForMissingOrNonDirectoryParent) {
    TempDir dir;
    const fs::path missing = dir / "no/such/dir/out.png";
    std::string message = writeError(missing, "x");
    EXPECT_TRUE(startsWith(message, missing.string() + ": cannot create temporary file"))
        << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;

    test::writeFile(dir / "plain", "file");
    message = writeError(dir / "plain/out.png", "x");
    EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
    EXPECT_EQ(test::readFile(dir / "plain"), "file");
}

TEST(AtomicWriteTest, FailedRenameLeavesTargetAndNoTemporary) {
    TempDir dir;
    fs::create_directory(dir / "target");
    test::writeFile(dir / "target/inside", "kept");
    const std::string message = writeError(dir / "target", "x");
    EXPECT_TRUE(startsWith(message, (dir / "target").string() + ": cannot replace file"))
        << message;
    EXPECT_EQ(test::readFile(dir / "target/inside"), "kept");
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"target"});
}

// A write that fails half way (here: the file-size limit, which binds root too) must leave the
// old file intact and remove the partial temporary.
TEST(AtomicWriteTest, FailedWriteLeavesExistingFileUnchanged) {
    TempDir dir;
    test::writeFile(dir / "map.png", "old contents");
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 4096;
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG, not a signal
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string message = writeError(dir / "map.png", std::string(100000, 'n'));
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previousHandler);

    EXPECT_TRUE(startsWith(message, (dir / "map.png").string() + ": cannot write temporary file"))
        << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_EQ(test::readFile(dir / "map.png"), "old contents");
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"map.png"});
}

// Root writes into read-only directories, so the write runs in a child that is not root (as
// root: uid 65534, no groups); a writable directory beside it shows the child can write at all.
TEST(AtomicWriteTest, ReadOnlyDirectoryLeavesExistingFileUnchanged) {
    TempDir dir;
    fs::permissions(dir.path(), fs::perms(0755));
    fs::create_directory(dir / "ro");
    fs::create_directory(dir / "open");
    test::writeFile(dir / "ro/map.png", "old contents");
    fs::permissions(dir / "ro/map.png", fs::perms(0644));
    fs::permissions(dir / "ro", fs::perms(0555));
    fs::permissions(dir / "open", fs::perms::all);
    const std::string message = test::inRestrictedChild({.unprivileged = true}, [&] {
        const std::string control = writeError(dir / "open/map.png", "new");
        return control.empty() ? writeError(dir / "ro/map.png", "new") : "control failed: " + control;
    });
    fs::permissions(dir / "ro", fs::perms::owner_all, fs::perm_options::add);
    EXPECT_TRUE(startsWith(message, (dir / "ro/map.png").string() + ": cannot create temporary file in " +
                                        (dir / "ro").string() + ": Permission denied"))
        << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 0) << message;
    EXPECT_EQ(test::readFile(dir / "ro/map.png"), "old contents");
    EXPECT_EQ(listing(dir / "ro"), std::vector<std::string>{"map.png"});
    EXPECT_EQ(test::readFile(dir / "open/map.png"), "new");
    EXPECT_EQ(listing(dir / "open"), std::vector<std::string>{"map.png"});
}

TEST(PngEncodingTest, Crc32MatchesKnownValues) {
    EXPECT_EQ(crc32(""), 0u);
    EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the standard CRC-32 check value
    EXPECT_EQ(pngChunk("IEND", ""), std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12));
}

}  // namespace
}  // namespace bumplab
