// SPDX-License-Identifier: BSD-3-Clause
#include "ModelerWindowInternals.h"

using namespace modeler;

namespace modeler
{
vtkStandardNewMacro(MonocleStyle);
} // namespace modeler

void ModelerWindow::OnChar(void*)
{
  const char* sym = this->Interactor->GetKeySym();
  const std::string key = sym ? sym : "";
  const bool control = this->Interactor->GetControlKey() != 0;
  for (const char* modifier : { "Shift", "Control", "Alt", "Meta", "Super", "Caps_Lock", "Num_Lock",
         "ISO_", "Hyper", "Mode_switch" })
  {
    if (key.empty() || key.rfind(modifier, 0) == 0)
    {
      return; // a modifier alone is no key
    }
  }
  this->Current->SetAbortFlag(1);
  WindowAct act = WindowAct::None;
  for (const WindowKey& k : WindowKeys)
  {
    if (*k.Syms && k.Control == control && HasSym(k.Syms, key))
    {
      act = k.Action;
    }
  }
  if (act != WindowAct::Quit)
  {
    this->QuitAsked = false;
  }
  switch (act)
  {
    case WindowAct::Save:
      this->Save();
      break;
    case WindowAct::Export:
      this->Export();
      break;
    case WindowAct::Frame:
      if (this->ModelActor->GetVisibility())
      {
        this->ModelView->ResetCamera(this->ModelBounds);
        this->RememberFraming();
        this->Trace->SetStatusText("The model is framed again.");
      }
      else
      {
        this->Trace->SetStatusText("No model to frame yet.");
      }
      break;
    case WindowAct::Quit:
      if (this->Dirty && !this->QuitAsked)
      {
        this->QuitAsked = true;
        this->Trace->SetStatusText("Unsaved edits: they are kept in " + this->Autosave +
          " and come back when the scene is opened again. Press q again to quit, Ctrl+S to "
          "save first.");
        break;
      }
      this->Interactor->TerminateApp();
      return;
    case WindowAct::None:
    {
      const std::string shown = (control ? "Ctrl+" : "") + key;
      this->Trace->SetStatusText("The key " + shown + " does nothing here: h shows the keys.");
      break;
    }
  }
  this->UpdateTitle();
  this->Window->Render();
}

std::string GetModelerWindowHelp()
{
  return WindowHelp();
}

std::string GetModelerWindowKeyTable()
{
  std::string table;
  for (int i = 0; i < vtkMonocleTraceWidget::GetNumberOfKeys(); ++i)
  {
    table += std::string(vtkMonocleTraceWidget::GetKeySyms(i)) + "\t" +
      (vtkMonocleTraceWidget::GetKeyControl(i) ? "ctrl" : "-") + "\t" +
      vtkMonocleTraceWidget::GetKeyName(i) + "\n";
  }
  for (const WindowKey& k : WindowKeys)
  {
    if (*k.Syms)
    {
      table += std::string(k.Syms) + "\t" + (k.Control ? "ctrl" : "-") + "\t" + k.Name + "\n";
    }
  }
  return table;
}
