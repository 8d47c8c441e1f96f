#pragma once
// An OSMesa (software, no display) OpenGL 3.2 core context that VTK renders into.
// Debian's VTK 9.1 is built for GLX only; it renders headless when
//  - an OSMesa context is current and a vtkGenericOpenGLRenderWindow is told it is current,
//  - GLEW's GLX look-ups are answered from OSMesa: glXGetProcAddressARB (and, for GLEW 2.2's
//    glxewInit, glXGetCurrentDisplay / glXQueryVersion / glXGetClientString) are exported
//    from our binary (ENABLE_EXPORTS) and so win over libGLX's,
//  - libOSMesa comes before VTK (and libGL) in the link, so GL 1.1 entry points resolve to it.
#include <vector>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;

namespace wap::render {

class OffscreenContext {
public:
  // Throws std::runtime_error when OSMesa cannot give a 3.2 core context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  vtkGenericOpenGLRenderWindow* window() const { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  int width_, height_;
  void* context_ = nullptr; // OSMesaContext
  std::vector<unsigned char> buffer_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
};

} // namespace wap::render
