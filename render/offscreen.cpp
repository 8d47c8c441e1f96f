#include "offscreen.h"

#include <GL/osmesa.h>
#include <cstring>
#include <stdexcept>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLogger.h>

// GLX answers for GLEW, exported from the executable (see offscreen.h). There is no X
// display: GLEW only needs a non-null one to finish glxewInit, and never uses it.
namespace {
char g_no_display; // the address stands for "a display"; nothing is ever stored in it
void* no_display() {
  return &g_no_display;
}
} // namespace

extern "C" {
__attribute__((visibility("default"))) void* glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<void*>(&no_display);
  return reinterpret_cast<void*>(OSMesaGetProcAddress(n));
}
__attribute__((visibility("default"))) void* glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major)
    *major = 1;
  if (minor)
    *minor = 4;
  return 1;
}
__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) {
  return "";
}
__attribute__((visibility("default"))) const char* glXQueryExtensionsString(void*, int) {
  return "";
}
}

namespace wap::render {

OffscreenContext::OffscreenContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_ERROR);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx)
    throw std::runtime_error("OSMesa could not create an OpenGL 3.2 core context");
  context_ = ctx;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa could not make its context current");
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetSize(width, height);
  window_->SetOffScreenRendering(1);
  window_->SetReadyForRendering(true);
  window_->SetIsDirect(true);
  window_->SetSupportsOpenGL(true);
  window_->SetForceMaximumHardwareLineWidth(1);
  vtkNew<vtkCallbackCommand> is_current;
  is_current->SetCallback([](vtkObject*, unsigned long, void*, void* call_data) {
    *static_cast<bool*>(call_data) = true;
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);
}

OffscreenContext::~OffscreenContext() {
  window_ = nullptr;
  if (context_)
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

} // namespace wap::render
