// SPDX-License-Identifier: BSD-3-Clause
// The Modeler window's render window: a frame that drew only some views copies only their
// rectangle to the screen, and the photo drawn once and then copied (see ModelerWindowFrame.h).
#include "vtk_glew.h" // before GL/glx.h (which includes GL/gl.h)

#include "ModelerWindowFrame.h"

#include "vtkCamera.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkXOpenGLRenderWindow.h"

#include <GL/glx.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <dlfcn.h>

namespace modeler
{
class ModelerRenderWindow : public vtkXOpenGLRenderWindow
{
public:
  static ModelerRenderWindow* New();
  vtkTypeMacro(ModelerRenderWindow, vtkXOpenGLRenderWindow);

  /// Copies the whole window, or only the drawn views' rectangle when the other views kept
  /// their pixels (see ModelerWindowFrame.h).
  void Frame() override;

  void SetCopyInPart(bool on) { this->CopyInPart = on; }
  void CopyWholeNext() { this->WholeNext = true; }
  int GetPartialFrames() const { return this->PartialFrames; }

protected:
  ModelerRenderWindow() = default;
  ~ModelerRenderWindow() override = default;

private:
  ModelerRenderWindow(const ModelerRenderWindow&) = delete;
  void operator=(const ModelerRenderWindow&) = delete;

  /// The pixel rectangle of the renderers that drew this frame; false when it is the whole
  /// window or when a partial copy would be wrong (first frame, new size, stereo, multisamples,
  /// a GLX without GLX_MESA_copy_sub_buffer).
  bool DrawnRect(std::array<int, 4>& rect);

  bool CopyInPart = true;
  bool WholeNext = false; // the screen lost pixels (an Expose): the next frame copies whole
  int PartialFrames = 0;
  int WholeSize[2] = { 0, 0 }; // the size of the last whole frame
  int WholeFramesAtSize = 0;   // whole frames since the size last changed
  int CopySubBuffer = -1;      // GLX_MESA_copy_sub_buffer: -1 not asked yet, 0 no, 1 yes
  void* CopySubBufferFunction = nullptr;
};

vtkStandardNewMacro(ModelerRenderWindow);

namespace
{
using CopySubBufferType = void (*)(Display*, GLXDrawable, int, int, int, int);
using GetProcAddressType = void (*(*)(const GLubyte*))();
using QueryExtensionsType = const char* (*)(Display*, int);
}

bool ModelerRenderWindow::DrawnRect(std::array<int, 4>& rect)
{
  const int* fb = this->DisplayFramebuffer ? this->DisplayFramebuffer->GetLastSize() : nullptr;
  if (!this->CopyInPart || this->WholeNext || !this->SwapBuffers || this->StereoRender ||
    this->MultiSamples > 1 || !fb || fb[0] != this->Size[0] || fb[1] != this->Size[1] ||
    this->WholeSize[0] != this->Size[0] || this->WholeSize[1] != this->Size[1] ||
    this->WholeFramesAtSize < 2)
  {
    // the display framebuffer or the screen may not hold the whole window: the first whole frame
    // at a new size can reach the screen through Mesa's back buffer of the old size (it learns
    // the new size at that frame's swap), so two whole frames before copying in part
    return false;
  }
  const bool screen = !this->UseOffScreenBuffers;
  if (screen)
  {
    if (this->FrameBlitMode != BlitToHardware || !this->DoubleBuffer || !this->WindowId ||
      !this->DisplayId)
    {
      return false;
    }
    if (this->CopySubBuffer < 0)
    {
      // looked up at run time: the window works (whole frames) with a GLX that lacks it
      this->CopySubBuffer = 0;
      auto query =
        reinterpret_cast<QueryExtensionsType>(::dlsym(RTLD_DEFAULT, "glXQueryExtensionsString"));
      auto getProc =
        reinterpret_cast<GetProcAddressType>(::dlsym(RTLD_DEFAULT, "glXGetProcAddressARB"));
      const char* extensions = query ? query(this->DisplayId, DefaultScreen(this->DisplayId)) : "";
      if (getProc && extensions && std::strstr(extensions, "GLX_MESA_copy_sub_buffer"))
      {
        this->CopySubBufferFunction = reinterpret_cast<void*>(
          getProc(reinterpret_cast<const GLubyte*>("glXCopySubBufferMESA")));
        this->CopySubBuffer = this->CopySubBufferFunction ? 1 : 0;
      }
    }
    if (this->CopySubBuffer != 1)
    {
      return false;
    }
  }
  int x0 = this->Size[0], y0 = this->Size[1], x1 = 0, y1 = 0;
  vtkCollectionSimpleIterator it;
  this->Renderers->InitTraversal(it);
  while (vtkRenderer* renderer = this->Renderers->GetNextRenderer(it))
  {
    if (!renderer->GetDraw())
    {
      continue;
    }
    int w, h, x, y;
    renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x + w);
    y1 = std::max(y1, y + h);
  }
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, this->Size[0]);
  y1 = std::min(y1, this->Size[1]);
  if (x1 <= x0 || y1 <= y0 || (x0 == 0 && y0 == 0 && x1 == this->Size[0] && y1 == this->Size[1]))
  {
    return false; // nothing drawn, or the whole window
  }
  rect = { { x0, y0, x1 - x0, y1 - y0 } };
  return true;
}

void ModelerRenderWindow::Frame()
{
  std::array<int, 4> r;
  if (!this->DrawnRect(r))
  {
    this->Superclass::Frame();
    if (this->SwapBuffers)
    {
      this->WholeNext = false;
      const bool same = this->WholeSize[0] == this->Size[0] && this->WholeSize[1] == this->Size[1];
      this->WholeFramesAtSize = same ? this->WholeFramesAtSize + 1 : 1;
      this->WholeSize[0] = this->Size[0];
      this->WholeSize[1] = this->Size[1];
    }
    return;
  }
  this->MakeCurrent();
  vtkOpenGLState* state = this->GetState();
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
    state->vtkglScissor(0, 0, this->Size[0], this->Size[1]);
    // the rectangle, colour and depth, into the display framebuffer (what GetPixelData reads)
    this->DisplayFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    this->DisplayFramebuffer->ActivateDrawBuffer(0);
    this->RenderFramebuffer->Bind(GL_READ_FRAMEBUFFER);
    this->RenderFramebuffer->ActivateReadBuffer(0);
    state->vtkglBlitFramebuffer(r[0], r[1], r[0] + r[2], r[1] + r[3], r[0], r[1], r[0] + r[2],
      r[1] + r[3], GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    if (!this->UseOffScreenBuffers)
    {
      // its colour into the X window's back buffer (the superclass's depth pass is skipped:
      // VTK reads depth from its own framebuffers, never from the X window)
      state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      state->vtkglDrawBuffer(GL_BACK_LEFT);
      this->DisplayFramebuffer->Bind(GL_READ_FRAMEBUFFER);
      this->DisplayFramebuffer->ActivateReadBuffer(0);
      state->vtkglBlitFramebuffer(r[0], r[1], r[0] + r[2], r[1] + r[3], r[0], r[1], r[0] + r[2],
        r[1] + r[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }
  state->PopFramebufferBindings();
  if (!this->UseOffScreenBuffers)
  {
    // the rectangle to the screen (x, y from the lower left corner, as GL's); an implicit
    // glFlush (GLX_MESA_copy_sub_buffer)
    reinterpret_cast<CopySubBufferType>(this->CopySubBufferFunction)(
      this->DisplayId, this->WindowId, r[0], r[1], r[2], r[3]);
  }
  ++this->PartialFrames;
}

/// The photo view's photo, drawn once and then copied (see ModelerWindowFrame.h).
class CachedPhoto : public vtkProp
{
public:
  static CachedPhoto* New();
  vtkTypeMacro(CachedPhoto, vtkProp);

  void SetPhoto(vtkImageActor* photo) { this->Photo = photo; }

  double* GetBounds() override { return this->Photo ? this->Photo->GetBounds() : nullptr; }
  vtkTypeBool HasTranslucentPolygonalGeometry() override { return 0; }
  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    if (this->Photo)
    {
      this->Photo->ReleaseGraphicsResources(window);
    }
    if (this->Cache)
    {
      this->Cache->ReleaseGraphicsResources(window);
      this->Cache = nullptr;
    }
    this->Key = {};
  }

  int RenderOpaqueGeometry(vtkViewport* viewport) override
  {
    auto* renderer = vtkRenderer::SafeDownCast(viewport);
    auto* window =
      renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
    if (!this->Photo || !this->Photo->GetVisibility() || !window)
    {
      return 0;
    }
    int w, h, x, y;
    renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    vtkImageData* image = this->Photo->GetMapper() ? this->Photo->GetMapper()->GetInput() : nullptr;
    const double* bg = renderer->GetBackground();
    const std::array<double, 12> key = { { double(this->Photo->GetMTime()),
      double(this->Photo->GetMapper() ? this->Photo->GetMapper()->GetMTime() : 0),
      double(image ? image->GetMTime() : 0), double(renderer->GetActiveCamera()->GetMTime()),
      double(w), double(h), double(x), double(y), bg[0], bg[1], bg[2],
      double(renderer->GetRenderWindow()->GetSize()[1]) } };
    // only into the window's own render framebuffer (not a selector's or an exporter's)
    vtkOpenGLState* state = window->GetState();
    unsigned int binding = 0, buffer = 0;
    state->GetCurrentDrawFramebufferState(binding, buffer);
    vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
    const bool ours = target && binding == target->GetFBOIndex() && window->GetMultiSamples() <= 1;
    if (ours && this->Cache && key == this->Key)
    {
      // the cleared view and the photo as last drawn: one copy instead of the textured quad
      this->Blit(state, this->Cache, target, 0, 0, x, y, w, h);
      ++this->Copies;
      return 1;
    }
    const int drawn = this->Photo->RenderOpaqueGeometry(viewport);
    if (ours)
    {
      state->PushFramebufferBindings();
      if (!this->Cache)
      {
        // one colour texture, the render framebuffer's format (a blit of the same format is a
        // copy, not a shader pass)
        this->Cache = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
        this->Cache->SetContext(window);
        this->Cache->PopulateFramebuffer(w, h, true, 1, VTK_UNSIGNED_CHAR, false, 0, 0);
      }
      else if (this->Cache->GetLastSize()[0] != w || this->Cache->GetLastSize()[1] != h)
      {
        this->Cache->Resize(w, h); // the view changed size
      }
      state->PopFramebufferBindings();
      this->Blit(state, target, this->Cache, x, y, 0, 0, w, h);
      this->Key = key;
    }
    return drawn;
  }

  int GetCopies() const { return this->Copies; }

protected:
  CachedPhoto() = default;
  ~CachedPhoto() override = default;

private:
  CachedPhoto(const CachedPhoto&) = delete;
  void operator=(const CachedPhoto&) = delete;

  static void Blit(vtkOpenGLState* state, vtkOpenGLFramebufferObject* from,
    vtkOpenGLFramebufferObject* to, int fx, int fy, int tx, int ty, int w, int h)
  {
    state->PushFramebufferBindings();
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    from->Bind(GL_READ_FRAMEBUFFER);
    from->ActivateReadBuffer(0);
    to->Bind(GL_DRAW_FRAMEBUFFER);
    to->ActivateDrawBuffer(0);
    state->vtkglBlitFramebuffer(
      fx, fy, fx + w, fy + h, tx, ty, tx + w, ty + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->PopFramebufferBindings();
  }

  vtkSmartPointer<vtkImageActor> Photo;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Cache;
  std::array<double, 12> Key{};
  int Copies = 0;
};

vtkStandardNewMacro(CachedPhoto);

vtkRenderWindow* NewModelerRenderWindow()
{
  return ModelerRenderWindow::New();
}

int GetPartialFrames(vtkRenderWindow* window)
{
  auto* w = ModelerRenderWindow::SafeDownCast(window);
  return w ? w->GetPartialFrames() : 0;
}

void SetCopyInPart(vtkRenderWindow* window, bool on)
{
  if (auto* w = ModelerRenderWindow::SafeDownCast(window))
  {
    w->SetCopyInPart(on);
  }
}

void CopyWholeNextFrame(vtkRenderWindow* window)
{
  if (auto* w = ModelerRenderWindow::SafeDownCast(window))
  {
    w->CopyWholeNext();
  }
}

vtkProp* NewCachedPhoto(vtkImageActor* photo)
{
  CachedPhoto* cached = CachedPhoto::New();
  cached->SetPhoto(photo);
  return cached;
}

int GetCachedPhotoCopies(vtkProp* cached)
{
  auto* c = CachedPhoto::SafeDownCast(cached);
  return c ? c->GetCopies() : 0;
}
} // namespace modeler
