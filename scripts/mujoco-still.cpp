// A still of an MJCF model by MuJoCo's own renderer, offscreen (no display): an OpenGL context
// on an EGL pbuffer (Mesa's surfaceless platform), the model at qpos0, written as an RGB PNG.
// Build and run (README, "In a simulator: MuJoCo"; libegl-dev and zlib1g-dev):
//   g++ -O1 -std=c++17 scripts/mujoco-still.cpp -o /tmp/mujoco-still -lmujoco -lEGL -lz
//   EGL_PLATFORM=surfaceless /tmp/mujoco-still DIR/mujoco/linkage.xml still.png
#include <EGL/egl.h>
#include <zlib.h>
#include <mujoco/mujoco.h>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

// One PNG chunk: length, type, data, CRC of type and data.
static void chunk(std::string& png, const char* type, const std::string& data) {
  const unsigned n = data.size();
  png += std::string{char(n >> 24), char(n >> 16), char(n >> 8), char(n)};
  const std::string body = type + data;
  png += body;
  const unsigned crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size());
  png += std::string{char(crc >> 24), char(crc >> 16), char(crc >> 8), char(crc)};
}

// rgb: rows top first, 3 bytes a pixel.
static bool write_png(const char* path, const std::vector<unsigned char>& rgb, unsigned w, unsigned h) {
  std::string raw;
  for (unsigned y = 0; y < h; ++y) raw += '\0' + std::string(reinterpret_cast<const char*>(rgb.data()) + 3 * w * y, 3 * w);
  uLongf size = compressBound(raw.size());
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 9) != Z_OK) return false;
  z.resize(size);
  std::string png = "\x89PNG\r\n\x1a\n", ihdr;
  for (unsigned v : {w, h}) ihdr += std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  ihdr += std::string{8, 2, 0, 0, 0};
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  FILE* f = std::fopen(path, "wb");
  const bool ok = f && std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (f) std::fclose(f);
  return ok;
}
int main(int argc, char** argv) {
  if (argc != 3) { std::fprintf(stderr, "usage: mujoco-still MODEL.xml OUT.png\n"); return 2; }
  EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (!eglInitialize(dpy, nullptr, nullptr)) { std::fprintf(stderr, "eglInitialize failed\n"); return 1; }
  const EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                             EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg; EGLint n = 0;
  if (!eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n) || n < 1) { std::fprintf(stderr, "no EGL config\n"); return 1; }
  const EGLint pb[] = {EGL_WIDTH, 1280, EGL_HEIGHT, 960, EGL_NONE};
  EGLSurface surf = eglCreatePbufferSurface(dpy, cfg, pb);
  eglBindAPI(EGL_OPENGL_API);
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, surf, surf, ctx)) { std::fprintf(stderr, "no EGL context\n"); return 1; }
  char err[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof err);
  if (!m) { std::fprintf(stderr, "%s\n", err); return 1; }
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  mjvScene scn; mjvCamera cam; mjvOption opt; mjrContext con;
  mjv_defaultScene(&scn); mjv_defaultCamera(&cam); mjv_defaultOption(&opt); mjr_defaultContext(&con);
  mjv_makeScene(m, &scn, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  for (int i = 0; i < 3; ++i) cam.lookat[i] = m->stat.center[i];
  cam.distance = 1.2 * m->stat.extent; cam.azimuth = 60; cam.elevation = -25;
  mjrRect vp = {0, 0, 1280, 960};
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  mjr_render(vp, &scn, &con);
  std::vector<unsigned char> rgb(3 * 1280 * 960);
  mjr_readPixels(rgb.data(), nullptr, vp, &con);
  std::vector<unsigned char> top_first(rgb.size());
  for (int y = 0; y < 960; ++y)  // OpenGL's rows run bottom-up
    std::copy(rgb.begin() + 3 * 1280 * (959 - y), rgb.begin() + 3 * 1280 * (960 - y), top_first.begin() + 3 * 1280 * y);
  if (!write_png(argv[2], top_first, 1280, 960)) { std::fprintf(stderr, "%s: cannot be written\n", argv[2]); return 1; }
  std::printf("rendered by %s\n", (const char*)eglQueryString(dpy, EGL_VENDOR));
  return 0;
}
