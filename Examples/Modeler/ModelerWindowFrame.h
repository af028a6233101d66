// SPDX-License-Identifier: BSD-3-Clause
// The Modeler window's render window (private to Examples/Modeler): VTK 9.1's X render window,
// except that a frame in which only some views drew copies only their rectangle to the screen;
// and the photo view's photo, drawn once and then copied (NewCachedPhoto below).
//
// Why (issue 21, a hover within a 60 Hz frame): VTK 9.1 ends every frame with three copies of
// the whole window — its render framebuffer into its display framebuffer (colour and depth), a
// shader pass writing that depth into the X window's back buffer, the colour into the back
// buffer — and glXSwapBuffers, which under Mesa's software rasterizer is an XPutImage of all
// 1200 × 500 pixels. A hover draws the photo view alone (the model view is kept, see
// ModelerWindowModel.cxx), yet paid for copying the unchanged model view and a depth nobody
// reads from the X window. Here such a frame copies the drawn views' rectangle into the display
// framebuffer (colour and depth: GetPixelData reads it), its colour into the back buffer, and
// that rectangle to the screen with GLX_MESA_copy_sub_buffer. Every other frame (the first two
// at a size, both views drawn, the frame after an Expose, stereo, multisampling, a GLX without
// that extension) is VTK's.
// The hover benchmark measures both (Testing/Benchmarks/RESULTS.md).
#ifndef ModelerWindowFrame_h
#define ModelerWindowFrame_h

// (the class is in ModelerWindowFrame.cxx: X11's headers define None, Bool, Status, … which the
// window's other sources must not see)
class vtkImageActor;
class vtkProp;
class vtkRenderWindow;

namespace modeler
{
/// A new render window of the Modeler window (the caller owns the reference): VTK 9.1's X render
/// window, copying in part the frames that drew only some views.
vtkRenderWindow* NewModelerRenderWindow();

/// Frames of `window` (made by NewModelerRenderWindow) that copied only the drawn views'
/// rectangle to the display.
int GetPartialFrames(vtkRenderWindow* window);

/// On (the default): a frame that drew only some views copies only their rectangle. Off: every
/// frame copies the whole window, as VTK does (the hover benchmark's reference).
void SetCopyInPart(vtkRenderWindow* window, bool on);

/// The next frame of `window` copies the whole window: the X server lost the window's pixels
/// (an Expose: the window was mapped again or uncovered) and the views not drawn must reach
/// the screen again.
void CopyWholeNextFrame(vtkRenderWindow* window);

/// A prop drawing `photo` (the caller owns the reference): the first time, and whenever the
/// photo, its camera, the view's size or background change, as the image actor draws it; then
/// the view's pixels as they were after it (cleared background and photo) are kept in a
/// framebuffer of their own and copied back instead — a hover redraws the preview over the
/// photo without rasterizing the photo again. Colour only: nothing reads the photo view's depth.
vtkProp* NewCachedPhoto(vtkImageActor* photo);
/// Frames in which `cached` (made by NewCachedPhoto) copied the photo instead of drawing it.
int GetCachedPhotoCopies(vtkProp* cached);
} // namespace modeler

#endif
