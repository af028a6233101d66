// SPDX-License-Identifier: BSD-3-Clause
// A filter's update that must fail: its error message, the failed request and the empty output
// asserted on the way (the contract of every Monocle filter on bad input).
#ifndef MonocleTestingFailedUpdate_h
#define MonocleTestingFailedUpdate_h

#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkTestErrorObserver.h"

#include <gtest/gtest.h>

#include <string>

namespace monocle
{
namespace testing
{
/// Updates `filter`, expects the request to fail and output 0 to be empty; returns the error.
inline std::string FailedUpdateError(vtkPolyDataAlgorithm* filter)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  return errors->GetErrorMessage();
}
}
}

#endif
