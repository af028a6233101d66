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
#include <vector>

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

namespace
{
enum class Act
{
  Limb,
  CrossSection,
  Pair,
  Surface,
  CurvedSurface,
  SideSurface,
  Unlabel,
  Delete,
  NewPart,
  Attach,
  Flip,
  Direction,
  EstimateDirection,
  AngleDown,
  AngleUp,
  Undo,
  Redo,
  Draw,
  ClearSelection,
  Help,
  EndDrawing,
  CloseDrawing,
  RemovePoint,
  CancelDrawing
};

struct KeyRow
{
  Act Action;
  const char* Syms; // X key symbols, space-separated
  bool Control;
  int WhileDrawing; // 0 not while drawing, 1 only then, 2 both
  const char* Name;
  const char* Help;
};

// The one table of the widget's keys: ProcessKey dispatches on it, GetKeyTableHelp lists it.
const KeyRow Keys[] = {
  { Act::Limb, "l", false, 0, "l", "limb edge (4.1)" },
  { Act::CrossSection, "c", false, 0, "c", "cross-section (4.1)" },
  { Act::Pair, "p", false, 0, "p", "symmetric pair (4.2)" },
  { Act::Surface, "s", false, 0, "s", "surface (4.2)" },
  { Act::CurvedSurface, "v", false, 0, "v", "curved surface (4.2)" },
  { Act::SideSurface, "b", false, 0, "b", "side: parallel to symmetry" },
  { Act::Unlabel, "u", false, 0, "u", "unlabel" },
  { Act::Delete, "x Delete BackSpace", false, 0, "x, Del", "delete the selection" },
  { Act::NewPart, "n", false, 0, "n", "new part" },
  { Act::Attach, "a", false, 0, "a", "attach last part to first" },
  { Act::Flip, "f", false, 0, "f", "flip parts' depth (4.1.2)" },
  { Act::Direction, "d", false, 0, "d", "direction (press twice)" },
  { Act::EstimateDirection, "D", false, 0, "D", "estimate the direction" },
  { Act::AngleDown, "bracketleft", false, 0, "[", "plane angle -1 degree" },
  { Act::AngleUp, "bracketright", false, 0, "]", "plane angle +1 degree" },
  { Act::Undo, "z", false, 0, "z", "undo" },
  { Act::Undo, "z", true, 2, "Ctrl+Z", "undo" },
  { Act::Redo, "y Z", false, 0, "y, Z", "redo" },
  { Act::Redo, "y Z", true, 2, "Ctrl+Y", "redo (or Ctrl+Shift+Z)" },
  { Act::Draw, "w", false, 0, "w", "draw a curve by points" },
  { Act::ClearSelection, "Escape", false, 0, "Esc", "clear the selection" },
  { Act::Help, "h", false, 2, "h", "this help (again: hide)" },
  { Act::EndDrawing, "Return KP_Enter", false, 1, "Return", "end it (Shift: closed)" },
  { Act::CloseDrawing, "k", false, 1, "k", "end it closed" },
  { Act::RemovePoint, "BackSpace Delete", false, 1, "BackSpace", "remove the last point" },
  { Act::CancelDrawing, "Escape w", false, 1, "Esc, w", "cancel the drawing" },
};
constexpr int KeyCount = int(sizeof(Keys) / sizeof(Keys[0]));

bool HasSym(const char* syms, const std::string& key)
{
  const std::string list = std::string(" ") + syms + " ";
  return list.find(" " + key + " ") != std::string::npos;
}

const KeyRow* FindKey(const std::string& key, bool control, bool drawing)
{
  for (const KeyRow& row : Keys)
  {
    const bool when = row.WhileDrawing == 2 || (row.WhileDrawing == 1) == drawing;
    if (row.Control == control && when && HasSym(row.Syms, key))
    {
      return &row;
    }
  }
  return nullptr;
}
/// RunEditKey's answer for a key that is not an edit of the scene.
constexpr int NotAnEdit = -2;

/// The keys that edit the scene through the representation alone: 1 when the scene changed, 0
/// when the edit was refused (the status says why), NotAnEdit for the other keys.
int RunEditKey(Act action, vtkMonocleTraceRepresentation* rep)
{
  switch (action)
  {
    case Act::Limb:
    case Act::CrossSection:
    case Act::Unlabel:
      return rep->LabelSelection(action == Act::Limb ? 1 : action == Act::CrossSection ? 2 : 0);
    case Act::Pair:
      return rep->PairSelection();
    case Act::Surface:
    case Act::CurvedSurface:
      return rep->SurfaceFromSelection(action == Act::CurvedSurface);
    case Act::SideSurface:
      return rep->SideSurfaceFromSelection();
    case Act::NewPart:
      return rep->NewPart();
    case Act::Attach:
      return rep->AttachSelection();
    case Act::Flip:
      return rep->FlipSelectedParts();
    case Act::EstimateDirection:
      return rep->ClearSymmetryDirection();
    case Act::AngleDown:
    case Act::AngleUp:
    {
      const double now = rep->GetPlaneAngle() > 0 ? rep->GetPlaneAngle() : 45.0;
      const double step = action == Act::AngleDown ? -1 : 1;
      return rep->SetPlaneAngle(std::min(89.0, std::max(1.0, now + step)));
    }
    case Act::Delete:
      return rep->DeleteSelection();
    case Act::Undo:
      return rep->Undo();
    case Act::Redo:
      return rep->Redo();
    default:
      return NotAnEdit;
  }
}
} // namespace

int vtkMonocleTraceWidget::GetNumberOfKeys()
{
  return KeyCount;
}

const char* vtkMonocleTraceWidget::GetKeySyms(int row)
{
  return row >= 0 && row < KeyCount ? Keys[row].Syms : nullptr;
}

bool vtkMonocleTraceWidget::GetKeyControl(int row)
{
  return row >= 0 && row < KeyCount && Keys[row].Control;
}

int vtkMonocleTraceWidget::GetKeyWhileDrawing(int row)
{
  return row >= 0 && row < KeyCount ? Keys[row].WhileDrawing : 0;
}

const char* vtkMonocleTraceWidget::GetKeyName(int row)
{
  return row >= 0 && row < KeyCount ? Keys[row].Name : nullptr;
}

const char* vtkMonocleTraceWidget::GetKeyHelp(int row)
{
  return row >= 0 && row < KeyCount ? Keys[row].Help : nullptr;
}

std::string vtkMonocleTraceWidget::GetKeyTableHelp()
{
  // two columns of "key  what", the drawing's keys apart
  const auto column = [](const KeyRow& row)
  {
    std::string cell = std::string(row.Name);
    cell.resize(std::max<std::size_t>(cell.size() + 1, 10), ' ');
    return cell + row.Help;
  };
  std::string text = "Mouse on the photo: point at an edge to preview it, click to add it;\n"
                     "click a curve: select it (Shift+click: add to the selection);\n"
                     "Ctrl+click: one more click for the selected traced curve\n";
  for (int pass = 0; pass < 2; ++pass)
  {
    text += pass == 0 ? "Keys (on the selection):\n" : "While drawing (w):\n";
    std::vector<std::string> cells;
    for (const KeyRow& row : Keys)
    {
      if ((row.WhileDrawing == 1) == (pass == 1))
      {
        cells.push_back(column(row));
      }
    }
    for (std::size_t i = 0; i < cells.size(); i += 2)
    {
      std::string line = "  " + cells[i];
      if (i + 1 < cells.size())
      {
        line.resize(std::max<std::size_t>(line.size() + 1, 38), ' ');
        line += cells[i + 1];
      }
      text += line + "\n";
    }
  }
  text.pop_back();
  return text;
}

int vtkMonocleTraceWidget::ProcessKey(const char* keySym, bool control)
{
  auto* rep = this->GetTraceRepresentation();
  if (!rep || !keySym)
  {
    return 0;
  }
  const std::string key = keySym;
  const bool drawing = rep->GetDrawing() != 0;
  const KeyRow* row = FindKey(key, control, drawing);
  if (!row)
  {
    return 0; // not the widget's: the application's, or unknown
  }
  // −1: not done; 0: handled, nothing edited; 1: the scene changed
  int edited = RunEditKey(row->Action, rep);
  if (edited == NotAnEdit)
  {
    switch (row->Action)
    {
      case Act::Help:
        rep->SetHelpVisibility(!rep->GetHelpVisibility());
        edited = 0;
        break;
      case Act::EndDrawing:
      case Act::CloseDrawing:
        edited = rep->EndDrawing(row->Action == Act::CloseDrawing ||
          (this->Interactor && this->Interactor->GetShiftKey()));
        break;
      case Act::RemovePoint:
        rep->RemoveLastDrawnPoint();
        edited = 0;
        break;
      case Act::CancelDrawing:
        rep->CancelDrawing();
        edited = 0;
        break;
      case Act::Draw:
        edited = rep->BeginDrawing() ? 0 : -1;
        break;
      case Act::Direction:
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
        break;
      case Act::ClearSelection:
        rep->ClearSelection();
        this->DirectionPending = false;
        rep->SetStatusText("Selection cleared.");
        edited = 0;
        break;
      default: // RunEditKey did it
        break;
    }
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
