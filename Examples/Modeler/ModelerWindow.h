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
};

/// Runs the window; the process exit code (0, or 1 with a message when the input cannot be
/// opened).
int RunModelerWindow(const ModelerWindowOptions& options);

#endif
