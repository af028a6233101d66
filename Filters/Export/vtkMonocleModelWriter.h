// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMonocleModelWriter
 * @brief   writes a textured model in the format its file name says — the exports of
 *          monocle-modeler and of Python's monocle.export, in one place.
 *
 * Input 0: the model (vtkPolyData with TextureCoordinates); input 1: its texture, the photo
 * (vtkImageData). By the file name's extension:
 *   .gltf  vtkMonocleGLTFWriter: one file, the texture embedded (TextureFileName's bytes as they
 *          are when set, else input 1 encoded as PNG), linear filtering
 *   .obj   vtkOBJWriter: OBJ + MTL (`map_Kd STEM-texture.png`) + the texture STEM-texture.png
 *   .ply   vtkPLYWriter, binary, `u v`, header `comment TextureFile STEM-texture.png` (and
 *          Comment when set) + the texture
 *   .vtp   vtkXMLPolyDataWriter, every array, field data `TextureFileName` + the texture
 * The texture is never written over the photo (its name is STEM-texture.png). Errors
 * (vtkErrorMacro, error code): no file name, another extension, no texture, a writer's failure.
 */
#ifndef vtkMonocleModelWriter_h
#define vtkMonocleModelWriter_h

#include "MonocleFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for GetFileFormat

class MONOCLEFILTERS_EXPORT vtkMonocleModelWriter : public vtkWriter
{
public:
  static vtkMonocleModelWriter* New();
  vtkTypeMacro(vtkMonocleModelWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  /// The photo's own file, embedded as it is in a glTF (optional).
  vtkSetStringMacro(TextureFileName);
  vtkGetStringMacro(TextureFileName);
  /// An extra header comment of a PLY (optional).
  vtkSetStringMacro(Comment);
  vtkGetStringMacro(Comment);
  ///@}

  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

  /// True for the file names this writer can write (.gltf, .obj, .ply, .vtp, any case).
  static bool CanWriteFile(const char* fileName);
  /// The format a file name asks for: its extension after the last dot, lower case ("" if none).
  static std::string GetFileFormat(const std::string& fileName);

protected:
  vtkMonocleModelWriter();
  ~vtkMonocleModelWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* TextureFileName = nullptr;
  char* Comment = nullptr;

private:
  vtkMonocleModelWriter(const vtkMonocleModelWriter&) = delete;
  void operator=(const vtkMonocleModelWriter&) = delete;
};

#endif
