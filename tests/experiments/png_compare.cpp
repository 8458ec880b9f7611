// png_compare A.png B.png: whether two screenshots show something and differ. Prints each one's
// size and number of distinct colours, and how many pixels differ; exits 0 when each has at
// least MIN_COLOURS colours (a blank page or an empty canvas has one or two) and at least
// MIN_DIFFERING pixels differ, 1 when not, 2 when a file cannot be read as a PNG.
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr size_t kMinColours = 8;
constexpr long kMinDiffering = 100;

struct Image {
  int width = 0, height = 0;
  std::vector<png_uint_32> rgba;  // one pixel each
};

bool read_png(const char* path, Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path)) {
    std::fprintf(stderr, "png_compare: %s: %s\n", path, png.message);
    return false;
  }
  png.format = PNG_FORMAT_RGBA;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(static_cast<size_t>(png.width) * png.height);
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    std::fprintf(stderr, "png_compare: %s: %s\n", path, png.message);
    return false;
  }
  return true;
}

size_t colours(const Image& image) {
  return std::set<png_uint_32>(image.rgba.begin(), image.rgba.end()).size();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: png_compare A.png B.png\n");
    return 2;
  }
  Image a, b;
  if (!read_png(argv[1], a) || !read_png(argv[2], b)) return 2;
  const size_t ca = colours(a), cb = colours(b);
  long differing = 0;
  if (a.width == b.width && a.height == b.height) {
    for (size_t i = 0; i < a.rgba.size(); ++i) differing += a.rgba[i] != b.rgba[i];
  } else {
    differing = static_cast<long>(a.rgba.size() + b.rgba.size());
  }
  std::printf("%s: %dx%d, %zu colours\n%s: %dx%d, %zu colours\n%ld pixels differ\n", argv[1],
              a.width, a.height, ca, argv[2], b.width, b.height, cb, differing);
  if (ca < kMinColours || cb < kMinColours) {
    std::printf("FAIL: a screenshot is blank (fewer than %zu colours)\n", kMinColours);
    return 1;
  }
  if (differing < kMinDiffering) {
    std::printf("FAIL: the screenshots do not differ (fewer than %ld pixels)\n", kMinDiffering);
    return 1;
  }
  return 0;
}
