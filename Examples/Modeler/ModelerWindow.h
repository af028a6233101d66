// SPDX-License-Identifier: BSD-3-Clause
// The Modeler window of monocle-modeler (run without --export/--screenshot): the photo with
// vtkMonocleTraceWidget on the left, the textured 3-D model on the right, rebuilt after every
// edit. See ModelerWindow.cxx and the README's "Modeler window" section.
#ifndef ModelerWindow_h
#define ModelerWindow_h

#include <string>

struct ModelerWindowOptions
{
  std::string Input;      ///< a photo (PNG, JPEG) or a scene file (.json)
  std::string Play;       ///< an event log (vtkInteractorEventRecorder) replayed after loading
  std::string Record;     ///< record the session's events into this log
  std::string Screenshot; ///< save the window as PNG (after Play) and exit, offscreen
  int Width = 1200, Height = 500;
  int Threads = 0;
  bool Offscreen = false; ///< render offscreen (Screenshot implies it)
};

/// Runs the window; the process exit code (0, or 1 with a message when the input cannot be
/// opened).
int RunModelerWindow(const ModelerWindowOptions& options);

class ModelerWindow;
class vtkRenderWindowInteractor;

/// The window opened on options.Input, drawn once, without its event loop (benchmarks and
/// tests drive it through the interactor): nullptr, with `error` saying why, when the input
/// cannot be opened. CloseModelerWindow deletes it.
ModelerWindow* OpenModelerWindow(const ModelerWindowOptions& options, std::string* error);
void CloseModelerWindow(ModelerWindow* window);
vtkRenderWindowInteractor* GetModelerWindowInteractor(ModelerWindow* window);
/// Frames that drew the model view (a frame that changed only the photo view does not).
int GetModelerWindowModelFrames(ModelerWindow* window);
/// Frames that copied only the views they drew (the photo view's rectangle) to the display
/// instead of the whole window (ModelerWindowFrame.h).
int GetModelerWindowPartialFrames(ModelerWindow* window);
/// On by default; off, every frame copies the whole window to the display as VTK 9.1 does (the
/// hover benchmark's reference).
void SetModelerWindowCopyInPart(ModelerWindow* window, bool on);
/// Frames that copied the photo view's photo from the pixels kept after it was last drawn
/// instead of drawing it again (ModelerWindowFrame.h, NewCachedPhoto).
int GetModelerWindowPhotoCopies(ModelerWindow* window);

/// The help the window shows with `h`: the widget's key table and the window's own keys.
std::string GetModelerWindowHelp();
/// Every key the window acts on, one per line: "KEYSYMS<TAB>ctrl|-<TAB>NAME" (the widget's
/// table, then the window's), what the help is built from.
std::string GetModelerWindowKeyTable();

#endif
