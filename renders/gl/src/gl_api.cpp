#include "gl_api.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::renders {

namespace {

struct Loaded {
  GlApi api;
  std::string error;  // empty when loaded
};

template <typename F>
bool bind(void* lib, const GlApi& api, const char* name, F& out) {
  void* p = nullptr;
  if (api.GetProcAddress != nullptr) {
    p = reinterpret_cast<void*>(api.GetProcAddress(name));
  }
  if (p == nullptr) p = dlsym(lib, name);
  out = reinterpret_cast<F>(p);
  return p != nullptr;
}

Loaded load() {
  Loaded out;
  const char* env = std::getenv("GYRORIG_OSMESA_LIBRARY");
  void* lib = nullptr;
  std::string tried;
  for (const char* name : {env, "libOSMesa.so.8", "libOSMesa.so"}) {
    if (name == nullptr || *name == '\0') continue;
    // RTLD_LOCAL: its gl* symbols stay out of the global namespace, so nothing else binds
    // to them by accident and they bind to nothing else.
    lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib != nullptr) break;
    const char* why = dlerror();
    tried += std::string(tried.empty() ? "" : "; ") + (why ? why : name);
    if (env != nullptr && name == env) break;  // an explicit choice is not second-guessed
  }
  if (lib == nullptr) {
    out.error = "cannot load OSMesa (" + tried + "); install libosmesa6";
    return out;
  }
  GlApi& a = out.api;
  // Kept loaded for the life of the process: contexts may be created at any time.
  bool ok = bind(lib, a, "OSMesaGetProcAddress", a.GetProcAddress);
  ok = bind(lib, a, "OSMesaCreateContextExt", a.CreateContextExt) && ok;
  ok = bind(lib, a, "OSMesaMakeCurrent", a.MakeCurrent) && ok;
  ok = bind(lib, a, "OSMesaDestroyContext", a.DestroyContext) && ok;
  std::string missing;
#define GYRORIG_GL_BIND(name)              \
  if (!bind(lib, a, "gl" #name, a.name)) { \
    missing += std::string(" gl") + #name; \
  }
  GYRORIG_GL_FUNCTIONS(GYRORIG_GL_BIND)
#undef GYRORIG_GL_BIND
  if (!ok || !missing.empty()) {
    out.error = "the OSMesa library lacks entry points:" + missing +
                (ok ? "" : " (or its OSMesa* functions)");
  }
  return out;
}

}  // namespace

const GlApi& gl() {
  static const Loaded loaded = load();  // thread-safe one-time initialisation
  if (!loaded.error.empty()) throw GlUnavailable(loaded.error);
  return loaded.api;
}

}  // namespace gyrorig::renders
