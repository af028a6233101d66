// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleGLTFWriter
 * @brief   writes a textured vtkPolyData as one self-contained glTF 2.0 file, headless.
 *
 * Input 0: the model (polygons are triangulated; point data `Normals` and texture coordinates
 * are written when present). Input 1 (optional): the texture, a vtkImageData of unsigned-char
 * point scalars (grey, grey+alpha, RGB, RGBA), embedded as PNG. The sampler filters linearly
 * (VTK's own glTF export samples NEAREST) and the file needs no render window, so it works on a
 * server without a display. The numeric contract (coordinate conventions, accessors) is in
 * Filters/Core/Gltf.h. The file is written atomically; the same input gives the same bytes.
 * Errors: no file name, no polygons, a texture that is not 8-bit, an unwritable file.
 */
#ifndef vtkMonocleGLTFWriter_h
#define vtkMonocleGLTFWriter_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkWriter.h"

class MONOCLEFILTERS_EXPORT vtkMonocleGLTFWriter : public vtkWriter
{
public:
  static vtkMonocleGLTFWriter* New();
  vtkTypeMacro(vtkMonocleGLTFWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// A PNG or JPEG file to embed as the texture as it is, instead of encoding input 1: no
  /// re-encoding (a JPEG photo stays a JPEG, and a megapixel photo is not compressed again). It
  /// must be the image input 1 holds (the texture coordinates' image).
  vtkSetStringMacro(TextureFileName);
  vtkGetStringMacro(TextureFileName);
  ///@}
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

protected:
  vtkMonocleGLTFWriter();
  ~vtkMonocleGLTFWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* TextureFileName = nullptr;

private:
  vtkMonocleGLTFWriter(const vtkMonocleGLTFWriter&) = delete;
  void operator=(const vtkMonocleGLTFWriter&) = delete;
};

#endif
