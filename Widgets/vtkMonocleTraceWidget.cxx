// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMonocleTraceWidget.h"

#include "vtkMonocleTraceRepresentation.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkWidgetCallbackMapper.h"
#include "vtkWidgetEvent.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkMonocleTraceWidget);

//------------------------------------------------------------------------------
vtkMonocleTraceWidget::vtkMonocleTraceWidget()
{
  this->ManagesCursor = 0;
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, vtkMonocleTraceWidget::MoveAction);
  this->CallbackMapper->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkWidgetEvent::Select,
    this, vtkMonocleTraceWidget::SelectAction);
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::CharEvent, vtkWidgetEvent::ModifyEvent, this, vtkMonocleTraceWidget::KeyAction);
}

void vtkMonocleTraceWidget::SetRepresentation(vtkMonocleTraceRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

vtkMonocleTraceRepresentation* vtkMonocleTraceWidget::GetTraceRepresentation()
{
  return vtkMonocleTraceRepresentation::SafeDownCast(this->WidgetRep);
}

void vtkMonocleTraceWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkMonocleTraceRepresentation::New();
  }
}

//------------------------------------------------------------------------------
bool vtkMonocleTraceWidget::InWidgetRenderer(int X, int Y)
{
  return this->CurrentRenderer && this->CurrentRenderer->IsInViewport(X, Y);
}

void vtkMonocleTraceWidget::Changed(bool edited)
{
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  if (edited)
  {
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  }
  this->Render();
}

void vtkMonocleTraceWidget::MoveAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkMonocleTraceWidget*>(w);
  auto* rep = self->GetTraceRepresentation();
  const int X = self->Interactor->GetEventPosition()[0];
  const int Y = self->Interactor->GetEventPosition()[1];
  if (!rep || !self->InWidgetRenderer(X, Y))
  {
    if (rep && self->PointerInside) // the pointer left the photo: no preview, no cursor note
    {
      self->PointerInside = false;
      rep->ClearPreview();
      self->Render();
    }
    return;
  }
  self->PointerInside = true;
  rep->DisplayToImage(X, Y, self->LastPointer);
  rep->SetExtendingPreview(self->Interactor->GetControlKey() != 0);
  rep->ComputeInteractionState(X, Y);
  self->Changed(false);
}

void vtkMonocleTraceWidget::SelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkMonocleTraceWidget*>(w);
  auto* rep = self->GetTraceRepresentation();
  const int X = self->Interactor->GetEventPosition()[0];
  const int Y = self->Interactor->GetEventPosition()[1];
  double xy[2];
  if (!rep || !self->InWidgetRenderer(X, Y) || !rep->DisplayToImage(X, Y, xy))
  {
    return;
  }
  self->EventCallbackCommand->SetAbortFlag(1); // the click is ours, not the style's
  if (rep->GetDrawing())
  {
    rep->AddDrawnPoint(xy[0], xy[1]);
    self->Changed(false);
    return;
  }
  if (self->Interactor->GetControlKey() && rep->GetNumberOfSelectedCurves() == 1)
  {
    // a further click of the selected curve (one curve of several clicks)
    self->Changed(rep->AddClickToSelection(xy[0], xy[1]) != 0);
    return;
  }
  const bool extend = self->Interactor->GetShiftKey() != 0;
  if (rep->SelectCurveAt(xy[0], xy[1], extend))
  {
    self->Changed(false);
    return;
  }
  rep->Preview(xy[0], xy[1]); // the edge under the click, even without a move before it
  const bool added = rep->AcceptPreview() != 0;
  self->Changed(added);
}

void vtkMonocleTraceWidget::KeyAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkMonocleTraceWidget*>(w);
  const char* sym = self->Interactor->GetKeySym();
  if (self->ProcessKey(sym, self->Interactor->GetControlKey() != 0))
  {
    self->EventCallbackCommand->SetAbortFlag(1);
  }
}

int vtkMonocleTraceWidget::ProcessKey(const char* keySym, bool control)
{
  auto* rep = this->GetTraceRepresentation();
  if (!rep || !keySym)
  {
    return 0;
  }
  const std::string key = keySym;
  int edited = -1; // −1: not ours; 0: handled, nothing edited; 1: the scene changed
  if (rep->GetDrawing() && !control)
  {
    // while drawing: the drawing's keys, and nothing else edits the scene
    if (key == "Return" || key == "KP_Enter" || key == "k")
    {
      const bool closed = key == "k" || (this->Interactor && this->Interactor->GetShiftKey());
      edited = rep->EndDrawing(closed);
    }
    else if (key == "BackSpace" || key == "Delete")
    {
      rep->RemoveLastDrawnPoint();
      edited = 0;
    }
    else if (key == "Escape" || key == "w")
    {
      rep->CancelDrawing();
      edited = 0;
    }
    else if (key == "h")
    {
      rep->SetHelpVisibility(!rep->GetHelpVisibility());
      edited = 0;
    }
    else
    {
      return 0;
    }
    this->Changed(edited > 0);
    return 1;
  }
  if (control)
  {
    if (key == "z" || key == "Z")
    {
      edited = key == "z" ? rep->Undo() : rep->Redo();
    }
    else if (key == "y")
    {
      edited = rep->Redo();
    }
  }
  else if (key == "h")
  {
    rep->SetHelpVisibility(!rep->GetHelpVisibility());
    edited = 0;
  }
  else if (key == "w")
  {
    edited = rep->BeginDrawing() ? 0 : -1;
  }
  else if (key == "l" || key == "c" || key == "u")
  {
    edited = rep->LabelSelection(key == "l" ? 1 : key == "c" ? 2 : 0);
  }
  else if (key == "p")
  {
    edited = rep->PairSelection();
  }
  else if (key == "s" || key == "v")
  {
    edited = rep->SurfaceFromSelection(key == "v");
  }
  else if (key == "b")
  {
    edited = rep->SideSurfaceFromSelection();
  }
  else if (key == "n")
  {
    edited = rep->NewPart();
  }
  else if (key == "a")
  {
    edited = rep->AttachSelection();
  }
  else if (key == "f")
  {
    edited = rep->FlipSelectedParts();
  }
  else if (key == "d")
  {
    if (!this->DirectionPending)
    {
      this->DirectionPending = true;
      std::copy(this->LastPointer, this->LastPointer + 2, this->DirectionStart);
      rep->SetStatusText("Symmetry direction: move along it and press d again.");
      edited = 0;
    }
    else
    {
      this->DirectionPending = false;
      edited = rep->SetSymmetryDirection(this->DirectionStart[0], this->DirectionStart[1],
        this->LastPointer[0], this->LastPointer[1]);
    }
  }
  else if (key == "D")
  {
    edited = rep->ClearSymmetryDirection();
  }
  else if (key == "bracketleft" || key == "bracketright")
  {
    const double now = rep->GetPlaneAngle() > 0 ? rep->GetPlaneAngle() : 45.0;
    const double next = std::min(89.0, std::max(1.0, now + (key == "bracketleft" ? -1 : 1)));
    edited = rep->SetPlaneAngle(next);
  }
  else if (key == "x" || key == "Delete" || key == "BackSpace")
  {
    edited = rep->DeleteSelection();
  }
  else if (key == "z")
  {
    edited = rep->Undo();
  }
  else if (key == "y" || key == "Z")
  {
    edited = rep->Redo();
  }
  else if (key == "Escape")
  {
    rep->ClearSelection();
    this->DirectionPending = false;
    edited = 0;
  }
  if (edited < 0)
  {
    return 0;
  }
  this->Changed(edited > 0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMonocleTraceWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectionPending: " << this->DirectionPending << "\n";
}
