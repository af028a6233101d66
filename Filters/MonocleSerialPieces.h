// SPDX-License-Identifier: BSD-3-Clause
// Piece requests for the serial filters (tracing, NURBS fitting, the reconstructions), private to
// Filters/. Under a piece request, UpdatePiece(p, n, ghost) — how ParaView and pvserver on n ranks
// ask — these filters follow ParaView's convention for filters that cannot be split: they run
// where all the data is, piece 0, which asks its inputs for everything (piece 0 of 1, the whole
// extent of an image), and give empty outputs on the other pieces. So the result is the same on
// 1, 2 or 4 ranks.
#ifndef MonocleSerialPieces_h
#define MonocleSerialPieces_h

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace monocle_vtk
{
/// The piece asked of output port 0 (0 when no piece was asked).
inline int RequestedPiece(vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  return info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
}

/// Asks input connection `info` for all its data: piece 0 of 1, no ghost levels, and the whole
/// extent when it is structured.
inline void RequestEverything(vtkInformation* info)
{
  if (!info)
  {
    return;
  }
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  }
}

/// RequestUpdateExtent of a serial filter: on piece 0, everything from every input connection;
/// on the other pieces the executive's default (the same piece upstream), which those pieces'
/// empty outputs do not use.
inline void RequestEverythingOnPieceZero(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector)
{
  if (RequestedPiece(outputVector) != 0)
  {
    return;
  }
  for (int port = 0; port < ports; ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      RequestEverything(inputVector[port]->GetInformationObject(i));
    }
  }
}
} // namespace monocle_vtk

#endif
