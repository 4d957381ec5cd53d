#include "ui/render/offscreen/osmesa_context.h"

#include <cstring>
#include <utility>

#include <dlfcn.h>

// glad first: it defines the GL types and guards <GL/gl.h>, which osmesa.h would include.
#include "ui/render/gl.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

namespace glance::render {

namespace {

constexpr int kMaxSize = 16384;

bool check_size(int width, int height, std::string& error) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    error = "offscreen size " + std::to_string(width) + "x" + std::to_string(height) +
            " is outside 1.." + std::to_string(kMaxSize);
    return false;
  }
  return true;
}

// OSMesa is opened on first use instead of being linked: libOSMesa pulls in LLVM, whose
// loading and static constructors cost ~100 ms at every start of every program that links it
// (glance-cli inspect/fk/augment would pay it without rendering anything).
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;

  OsMesaApi() {
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
    if (lib == nullptr) {
      error = std::string("cannot load libOSMesa.so.8 (Debian package libosmesa6): ") + dlerror();
      return;
    }
    create_context_attribs = reinterpret_cast<decltype(create_context_attribs)>(
        dlsym(lib, "OSMesaCreateContextAttribs"));
    destroy_context =
        reinterpret_cast<decltype(destroy_context)>(dlsym(lib, "OSMesaDestroyContext"));
    make_current = reinterpret_cast<decltype(make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    get_proc_address =
        reinterpret_cast<decltype(get_proc_address)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!create_context_attribs || !destroy_context || !make_current || !get_proc_address)
      error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa 11.2 or newer is needed)";
  }
  bool ok() const { return error.empty(); }
};

const OsMesaApi& osmesa() {
  static const OsMesaApi api;
  return api;
}

}  // namespace

OsMesaContext::~OsMesaContext() { destroy(); }

OsMesaContext::OsMesaContext(OsMesaContext&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      buffer_(std::move(other.buffer_)),
      width_(std::exchange(other.width_, 0)),
      height_(std::exchange(other.height_, 0)) {}

OsMesaContext& OsMesaContext::operator=(OsMesaContext&& other) noexcept {
  if (this != &other) {
    destroy();
    context_ = std::exchange(other.context_, nullptr);
    buffer_ = std::move(other.buffer_);  // the vector's storage, which OSMesa draws into, moves
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
  }
  return *this;
}

void OsMesaContext::destroy() {
  if (context_ != nullptr) {
    osmesa().destroy_context(static_cast<OSMesaContext>(context_));
    context_ = nullptr;
  }
}

bool OsMesaContext::create(int width, int height, std::string& error) {
  destroy();
  if (!check_size(width, height, error)) return false;
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  if (!osmesa().ok()) {
    error = osmesa().error;
    return false;
  }
  context_ = osmesa().create_context_attribs(attributes, nullptr);
  if (context_ == nullptr) {
    error =
        "OSMesa could not create an OpenGL 3.3 core profile context (this needs Mesa's "
        "gallium OSMesa with llvmpipe, e.g. Debian's libosmesa6)";
    return false;
  }
  return resize(width, height, error);
}

bool OsMesaContext::resize(int width, int height, std::string& error) {
  if (context_ == nullptr) {
    error = "no OSMesa context";
    return false;
  }
  if (!check_size(width, height, error)) return false;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  width_ = width;
  height_ = height;
  if (!make_current()) {
    error = "OSMesaMakeCurrent failed for " + std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  return true;
}

bool OsMesaContext::make_current() const {
  if (context_ == nullptr) return false;
  // OSMesaMakeCurrent takes a non-const buffer: GL writes the frame into it.
  auto* buffer = const_cast<std::uint8_t*>(buffer_.data());
  return osmesa().make_current(static_cast<OSMesaContext>(context_), buffer, GL_UNSIGNED_BYTE,
                               width_, height_) == GL_TRUE;
}

void OsMesaContext::finish() const {
  if (context_ != nullptr && glad_glFinish != nullptr) glFinish();
}

void OsMesaContext::read_top_down(std::vector<std::uint8_t>& rgba) const {
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  rgba.resize(row * static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgba.data() + row * static_cast<std::size_t>(y),
                buffer_.data() + row * static_cast<std::size_t>(height_ - 1 - y), row);
  }
}

GlProc OsMesaContext::proc_address(const char* name) {
  if (!osmesa().ok()) return nullptr;
  return reinterpret_cast<GlProc>(osmesa().get_proc_address(name));
}

}  // namespace glance::render
