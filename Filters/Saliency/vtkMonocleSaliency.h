// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleSaliency
 * @brief   tensor-voting saliency of a photo (§2.1 of François & Medioni), computed once.
 *
 * Input: a 2-D vtkImageData (XY plane, one slice) whose point scalars (or the array chosen with
 * SetInputArrayToProcess) are grey, grey+alpha, RGB or RGBA of any scalar type — as any VTK image
 * reader delivers a photo. Without point scalars the cell scalars are used (ParaView's GDAL
 * reader gives one cell per pixel); the output arrays then are cell data on the same grid. Integer
 * pixels are divided by their type's maximum, floating pixels are taken as intensities in [0, 1];
 * NaN and Inf pixels are replaced by 0 (a warning says how many) and never reach the output.
 *
 * Output: a vtkImageData with the input's origin and spacing and these float arrays (point data,
 * or cell data for a cell-data photo):
 * - `Lambda1`, `Lambda2`: eigenvalues of the voted tensor, Lambda1 ≥ Lambda2 ≥ 0;
 * - `Orientation`: θ ∈ [0, π) radians from the image x axis (counter-clockwise, y up), the
 *   tangent of the curve through the pixel (the tensor's main axis e1 is the curve normal);
 * - `CurveSaliency` = λ1 − λ2 (active scalars): salient curves are its crest lines;
 * - `JunctionSaliency` = λ1λ2/(λ1+λ2)² ∈ [0, 1/4]: junctions are its local maxima.
 * Values are normalised so that a long straight edge scores CurveSaliency ≈ 1 along itself.
 * The numeric contract (field, tokens, units) is in Filters/Saliency/Core/Saliency.h.
 *
 * Tokens come from cv::Canny (LowThreshold/HighThreshold on the Sobel gradient magnitude of the
 * [0, 1] grey image; equal thresholds turn hysteresis off). Votes use Franken's steerable field
 * exp(−r²/2σ²)·cos^{2n}(angle) with σ = Scale pixels, evaluated either directly or with FFTs
 * (VotingMethod); both give the same field to float rounding and Automatic picks the faster.
 *
 * Streaming and MPI: the filter answers update-extent requests for a piece with the piece grown
 * by the voting radius plus the detector's support (GetInputMargin()), so vtkImageDataStreamer or
 * ParaView's parallel pieces give the same field as one whole-image pass. Canny's hysteresis is
 * global: when LowThreshold < HighThreshold the filter asks for the whole input image (the voting,
 * the expensive part, is still done only for the requested piece). Piece requests
 * (UpdatePiece(p, n, ghost), how ParaView and pvserver on n ranks ask) are answered the same way:
 * the input is asked for that extent as piece 0 of 1, so a reader that splits its image by pieces
 * still gives the margin, and one that cannot split (ParaView's GDAL reader) gives the photo on
 * every rank; the output is piece p (with its ghost levels) of the whole-image field.
 *
 * Photo frame: the field is in VTK's image frame, y up (the PNG/JPEG readers': row 0 is the
 * photo's bottom row; a scene file's y-down point (x, y) is (x, H − 1 − y) here). ParaView's GDAL
 * raster reader (File › Open of a PNG or JPEG) gives the top row first, y down; its output — cell
 * data with the field array MAP_PROJECTION that reader always adds — is recognised and its rows
 * are flipped, so the field, seeds, edges and models are the same whichever reader opened the
 * photo (GetFlippedRows() tells). Such an input must be whole (that reader always gives all of
 * it).
 *
 * Threads: NumberOfThreads std::threads (0 = all cores) in both VTK builds; the result is
 * bit-identical for any thread count. Progress is reported during voting and AbortExecute is
 * honoured (the output is then empty).
 *
 * Errors (vtkErrorMacro, failed request, empty output): no input scalars, an empty image, a 3-D
 * volume, more than MaximumNumberOfPixels pixels, more than 4 components, invalid parameters.
 */
#ifndef vtkMonocleSaliency_h
#define vtkMonocleSaliency_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

namespace monocle
{
class SaliencyWorkspace;
}

class MONOCLEFILTERS_EXPORT vtkMonocleSaliency : public vtkImageAlgorithm
{
public:
  static vtkMonocleSaliency* New();
  vtkTypeMacro(vtkMonocleSaliency, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of VotingMethod.
  enum VotingMethods
  {
    AUTOMATIC = 0,
    DIRECT = 1,
    FOURIER = 2
  };

  ///@{
  /**
   * σ of the voting field in pixels, in [0.5, 200] (default 2.5, best for tracing the edges of
   * photos: 96.9 % of traced points on human boundaries in BSDS500 against 92.7 % at σ = 5). Larger
   * scales bridge larger gaps and smooth more; the field reaches R = ceil(3σ) pixels.
   */
  vtkSetClampMacro(Scale, double, 0.5, 200.0);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Canny thresholds on the L2 Sobel gradient magnitude of the grey image in [0, 1] (a unit step
   * gives 4). Defaults 0.15 and 0.4 (the photo settings, with DerivativeScale 2), i.e. about 10
   * and 26 grey levels of an 8-bit photo per pixel; the paper's edge image is 0.25 and 0.6 with
   * DerivativeScale 0. Equal values disable hysteresis, which makes the detector local (smaller
   * streamed pieces).
   */
  vtkSetClampMacro(LowThreshold, double, 0.0, 1.0e6);
  vtkGetMacro(LowThreshold, double);
  vtkSetClampMacro(HighThreshold, double, 0.0, 1.0e6);
  vtkGetMacro(HighThreshold, double);
  ///@}

  ///@{
  /**
   * σ_d of the Gaussian derivative the edge tokens are found with, pixels in [0, 20] (default 2;
   * 0 is the 3×3 Sobel gradient of the unblurred photo, the paper's edge image): a blur of 2 px
   * keeps fine texture (thatch, grass, wood grain) from outvoting the boundary of a region, and
   * the gradient is rescaled so that the thresholds keep their units. With the tracer's crossing
   * (BridgeLength 8), thresholds 0.15/0.4 and TokenTangentWeight 100 (all the defaults: the photo
   * settings) it is the tracing of photos measured in Testing/Benchmarks/RESULTS.md. See
   * Filters/Saliency/Core/Saliency.h, "Tokens" and "Defaults".
   */
  vtkSetClampMacro(DerivativeScale, double, 0.0, 20.0);
  vtkGetMacro(DerivativeScale, double);
  ///@}

  ///@{
  /**
   * Weight of the edge tokens' own tangents in the Orientation output near them, in [0, 1000]
   * (default 100; 0: the voted tangent alone, the paper's). On the pixel grid a straight edge's
   * tokens form a staircase whose votes lean towards the rows (up to 7° off); with 100 and
   * DerivativeScale 2 the median error on straight step edges is ≤ 0.5°. Lambda1, Lambda2 and both
   * saliencies are unchanged. See Filters/Saliency/Core/Saliency.h, "Tangents".
   */
  vtkSetClampMacro(TokenTangentWeight, double, 0.0, 1000.0);
  vtkGetMacro(TokenTangentWeight, double);
  ///@}

  ///@{
  /**
   * Low-contrast photos (default 0.8; 0 = absolute thresholds): with hysteresis, both thresholds
   * are multiplied by s = clamp(C / ContrastReference, 0.1, 1), C the 99th percentile of the
   * photo's gradient magnitude, so that a photo whose strongest edges are faint (a limb 0.05 grey
   * levels off its background) still gives tokens; photos with C ≥ ContrastReference (every
   * bundled and BSDS500 photo: C = 0.98–2.9) keep the absolute thresholds. GetThresholdScale() is
   * the s of the last execution. See Filters/Saliency/Core/Saliency.h, "Low-contrast photos".
   */
  vtkSetClampMacro(ContrastReference, double, 0.0, 1.0e6);
  vtkGetMacro(ContrastReference, double);
  ///@}

  ///@{
  /**
   * n in the angular profile cos^{2n} of the stick field, 1..8 (default 4): higher is more
   * selective in direction, and costs one more FFT per step.
   */
  vtkSetClampMacro(AngularExponent, int, 1, 8);
  vtkGetMacro(AngularExponent, int);
  ///@}

  ///@{
  /**
   * AUTOMATIC (default) picks the faster of DIRECT (scatter, ∝ edges·σ²) and FOURIER (FFT
   * convolutions, independent of σ); they compute the same field.
   */
  vtkSetClampMacro(VotingMethod, int, AUTOMATIC, FOURIER);
  vtkGetMacro(VotingMethod, int);
  void SetVotingMethodToAutomatic() { this->SetVotingMethod(AUTOMATIC); }
  void SetVotingMethodToDirect() { this->SetVotingMethod(DIRECT); }
  void SetVotingMethodToFourier() { this->SetVotingMethod(FOURIER); }
  ///@}

  ///@{
  /// Threads used for voting; 0 (default) uses every core. The result does not depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Largest accepted input, in pixels (default 2^26 = 67,108,864, e.g. 8192 × 8192).
  vtkSetClampMacro(MaximumNumberOfPixels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPixels, vtkIdType);
  ///@}

  /// Pixels of input the filter needs around a requested piece (voting radius + detector).
  int GetInputMargin();

  /**
   * The filter keeps the FFT kernels and tile buffers of its last execution so that re-running
   * it (a parameter changed) is faster, and it writes a re-execution into its previous output
   * arrays when nothing else holds them any more (no fresh memory to fault in, ~10 ms on a
   * megapixel); this frees both. GetWorkspaceSize() is the size of the first in bytes.
   */
  void ReleaseWorkspace();
  vtkIdType GetWorkspaceSize();

  /**
   * "AVX2" or "baseline": the instruction set the FOURIER method's tile work runs with on this
   * processor (monocle::FourierInstructionSet in Filters/Saliency/Core/Saliency.h). Both give the
   * same field bit for bit; the environment variable MONOCLE_SALIENCY_BASELINE=1 forces "baseline".
   */
  static const char* GetFourierInstructionSet();

  ///@{
  /// About the last execution: tokens that voted, the method used (DIRECT or FOURIER), and how
  /// many NaN/Inf input pixels were replaced by 0.
  vtkGetMacro(NumberOfTokens, vtkIdType);
  vtkGetMacro(VotingMethodUsed, int);
  vtkGetMacro(NumberOfNonFinitePixels, vtkIdType);
  /// The factor the Canny thresholds were multiplied by (1 unless the photo's contrast is low).
  vtkGetMacro(ThresholdScale, double);
  /// 1 when the input was recognised as a y-down raster (ParaView's GDAL reader, see the class
  /// documentation) and its rows were flipped into VTK's image frame.
  vtkGetMacro(FlippedRows, vtkTypeBool);
  ///@}

protected:
  vtkMonocleSaliency();
  ~vtkMonocleSaliency() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Scale = 2.5;
  double LowThreshold = 0.15;
  double HighThreshold = 0.4;
  double ContrastReference = 0.8;
  double DerivativeScale = 2.0;
  double TokenTangentWeight = 100.0;
  int AngularExponent = 4;
  int VotingMethod = AUTOMATIC;
  int NumberOfThreads = 0;
  vtkIdType MaximumNumberOfPixels = vtkIdType(1) << 26;

  vtkIdType NumberOfTokens = 0;
  int VotingMethodUsed = DIRECT;
  vtkIdType NumberOfNonFinitePixels = 0;
  double ThresholdScale = 1.0;
  vtkTypeBool FlippedRows = 0;

private:
  monocle::SaliencyWorkspace* Workspace;
  struct OutputArrays;
  OutputArrays* Previous; // the five maps of the last execution
  vtkMonocleSaliency(const vtkMonocleSaliency&) = delete;
  void operator=(const vtkMonocleSaliency&) = delete;
};

#endif
