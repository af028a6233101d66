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
 * Filters/Export/Core/Gltf.h. The file is written atomically; the same input gives the same bytes.
 * The photo's camera (issue 18): when the model carries the field array `PhotoCamera` (the §4
 * filters and vtkMonocleSceneReconstruction give it one when they have the photo: perspective
 * 0/1, focal length, the view's centre, the photo's width and height, world units), the file
 * gets a "photo camera" node through which a viewer shows the photo's view (WriteCamera).
 * Errors: no file name, no polygons, a texture that is not 8-bit, a PhotoCamera that is not 6
 * finite components with a positive size (and focal length, perspective), an unwritable file.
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

  ///@{
  /// Write the model's `PhotoCamera` as the file's camera (default on; off: no camera, the file
  /// as before issue 18).
  vtkSetMacro(WriteCamera, vtkTypeBool);
  vtkGetMacro(WriteCamera, vtkTypeBool);
  vtkBooleanMacro(WriteCamera, vtkTypeBool);
  ///@}

protected:
  vtkMonocleGLTFWriter();
  ~vtkMonocleGLTFWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* TextureFileName = nullptr;
  vtkTypeBool WriteCamera = 1;

private:
  vtkMonocleGLTFWriter(const vtkMonocleGLTFWriter&) = delete;
  void operator=(const vtkMonocleGLTFWriter&) = delete;
};

#endif
