<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- the whole pipeline: a scene file to the textured model -->
    <SourceProxy name="MonocleSceneModel" class="vtkMonocleSceneReconstruction" label="Monocle Scene Model">
      <Documentation short_help="The textured model of a Monocle scene file (the whole pipeline)."
        long_help="Runs saliency, tracing, NURBS fitting and the generalized-cylinder and symmetric reconstructions on a scene file, as monocle-modeler does.">
        Outputs the model (Normals, TextureCoordinates) and the photo, its texture. Every
        parameter comes from the scene file (docs/scene-format.md).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The scene file (.monocle.json).</Documentation>
        <Hints>
          <FileChooser extensions="json" file_description="Monocle scene"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads of the saliency (0: all cores).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Model" index="0"/>
      <OutputPort name="Photo" index="1"/>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
    <!-- the clicks of a scene, placed in the render view: vtkMonocleSceneClicks -->
    <SourceProxy name="MonocleSceneClicks" class="vtkMonocleSceneClicks" label="Monocle Clicks">
      <Documentation short_help="Place, move, group and label seed clicks on the photo (Edge Tracer's Seeds, the scene file's curves)."
        long_help="The paper's interaction (§2.2 coarse clicks, §4 labels) in the render view: ParaView's poly-line widget places and moves the clicks on the photo; the Curves table groups and labels them.">
        Points: the clicks, in the photo's frame (the Monocle photo readers' and Saliency's;
        z is dropped). In the render view (the widget shown while the source is selected):
        tick Show Spline, then drag a handle to move a click, Alt+Click to add a click beyond
        the selected end click (before it when that is the first), Ctrl+Click to insert one on
        the line, Shift+Click to remove one, P to put the selected click on the photo under the
        cursor; or type them into the table; Apply traces them. The line between the
        handles only shows their order. Click Curve Ids: the curve (CurveId) of each click, in
        click order; a click beyond the list is a curve of its own, CurveId = its index. Curve
        Labels: per curve its CurveId, Label by name (Unlabelled, LimbEdge, CrossSection,
        SymmetricPair, Surface; or limb, cross-section, symmetric, surface as in the scene file),
        PartId and Partner (the CurveId of its symmetric partner, −1 for none; partners name each
        other); Curves (advanced) takes the same rows with the Label as a number.
        Attachments: (child PartId, parent PartId). The output (one
        vertex per click, point arrays CurveId, Label, PartId, Partner) goes to the Edge
        Tracer's Seeds input (clicks sharing a CurveId are one curve) and is saved as a scene
        file with File › Save Data (Monocle scene, .monocle.json). Base Scene (optional): the
        Seeds output of a Monocle Scene Reader, whose photo, parameters, parts, surfaces and
        drawn curves the saved scene keeps (clicks with a drawn curve's CurveId replace it).
      </Documentation>
      <InputProperty name="BaseScene" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: data with the field array SceneJSON (the Seeds output of Monocle Scene Reader); the saved scene keeps its photo, parameters, parts, surfaces and drawn curves.</Documentation>
      </InputProperty>
      <!-- one click to start with: ParaView's poly-line widget needs a handle, and with none it
           keeps two hidden ones of its own that Apply would add as clicks -->
      <DoubleVectorProperty name="Points" command="SetPoint" set_number_command="SetNumberOfPoints"
                            repeat_command="1" use_index="1" number_of_elements_per_command="3"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>The clicks, x y z in the photo's frame (z is dropped): the handles of the render view's poly-line widget. One click at the photo's origin to start with, to drag where it belongs.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClickCurveIds" label="Click Curve Ids" command="SetClickCurveId"
                         set_number_command="SetNumberOfClickCurveIds" repeat_command="1"
                         use_index="1" number_of_elements_per_command="1"
                         number_of_elements="0" default_values="none">
        <Documentation>The CurveId of each click, in click order (clicks sharing one are one curve); a click beyond the list: CurveId = its index.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Curves" command="AddCurve" clean_command="RemoveAllCurves"
                         repeat_command="1" number_of_elements_per_command="4"
                         number_of_elements="0" default_values="none" panel_visibility="advanced">
        <Documentation>Per curve: CurveId, Label as a number (0 Unlabelled, 1 LimbEdge, 2 CrossSection, 3 SymmetricPair, 4 Surface), PartId, Partner (CurveId or −1); Curve Labels takes the Label by name. A curve is labelled in one of the two.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="CurveLabels" label="Curve Labels" command="AddCurveLabel"
                            clean_command="RemoveAllCurveLabels" repeat_command="1"
                            number_of_elements_per_command="4" number_of_elements="0"
                            default_values="none">
        <Documentation>Per curve: CurveId, Label by name (Unlabelled, LimbEdge, CrossSection, SymmetricPair, Surface, or the scene file's unlabelled, limb, cross-section, symmetric, surface), PartId, Partner (CurveId or −1). A row may name a drawn curve of the Base Scene to relabel it. An unknown name is an error that names it.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Attachments" command="AddAttachment" clean_command="RemoveAllAttachments"
                         repeat_command="1" number_of_elements_per_command="2"
                         number_of_elements="0" default_values="none">
        <Documentation>(child PartId, parent PartId): the child part is attached to its parent (§4.1).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Clicks" panel_widget="InteractivePolyLine">
        <Property name="Points" function="HandlePositions"/>
      </PropertyGroup>
      <PropertyGroup label="Curves and labels">
        <Property name="ClickCurveIds"/>
        <Property name="CurveLabels"/>
        <Property name="Curves"/>
        <Property name="Attachments"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
    <!-- the scene file: File > Open on a .monocle.json -->
    <SourceProxy name="MonocleSceneReader" class="vtkMonocleSceneReader" label="Monocle Scene Reader">
      <Documentation short_help="Read a Monocle scene file (photo, labelled clicks and drawn curves)."
        long_help="Reads a scene file (docs/scene-format.md): the photo, the clicks to trace and the drawn curves with their labels and relations.">
        Outputs: the photo; the seeds (one vertex per click, for Edge Tracer's Seeds input) and
        the drawn curves, both with CurveId, Label, PartId and Partner arrays and the scene's
        relations as field arrays.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The scene file (.json).</Documentation>
        <Hints>
          <FileChooser extensions="json" file_description="Monocle scene"/>
          <ReaderFactory extensions="monocle.json" file_description="Monocle scene"/>
        </Hints>
      </StringVectorProperty>
      <OutputPort name="Photo" index="0"/>
      <OutputPort name="Seeds" index="1"/>
      <OutputPort name="DrawnCurves" index="2"/>
      <Hints>
        <ReaderFactory extensions="monocle.json" file_description="Monocle scene"/>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
    <!-- Photos in the scene frame. ParaView also opens PNG/JPEG with its GDAL raster reader,
         whose rows run top first (y down): the photo then shows upside down, though Saliency
         recognises that reader's output and flips it (vtkMonocleSaliency.h). These readers are
         VTK's PNG/JPEG readers under a name that says which one to pick in File > Open. -->
    <SourceProxy name="MonoclePNGPhotoReader" class="vtkPNGReader" label="Monocle Photo (PNG)">
      <Documentation short_help="Read a PNG photo the right way up for Monocle (y up, one point per pixel)."
        long_help="Reads a PNG photo in the frame of the Monocle filters and scene files.">
        VTK's PNG reader: one point per pixel, the photo's bottom row at y = 0, the frame of the
        Monocle filters and of scene files (a scene's y-down point (x, y) is (x, H - 1 - y)).
        Pick it in File > Open rather than the GDAL reader, whose photo shows upside down.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .png photo.</Documentation>
        <Hints>
          <FileChooser extensions="png" file_description="PNG photo"/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="png" file_description="Monocle Photo, right way up (PNG)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MonocleJPEGPhotoReader" class="vtkJPEGReader" label="Monocle Photo (JPEG)">
      <Documentation short_help="Read a JPEG photo the right way up for Monocle (y up, one point per pixel)."
        long_help="Reads a JPEG photo in the frame of the Monocle filters and scene files.">
        VTK's JPEG reader: one point per pixel, the photo's bottom row at y = 0, the frame of the
        Monocle filters and of scene files (a scene's y-down point (x, y) is (x, H - 1 - y)).
        Pick it in File > Open rather than the GDAL reader, whose photo shows upside down.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .jpg or .jpeg photo.</Documentation>
        <Hints>
          <FileChooser extensions="jpg jpeg" file_description="JPEG photo"/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="jpg jpeg" file_description="Monocle Photo, right way up (JPEG)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <!-- the scene file from the clicks: vtkMonocleSceneWriter -->
    <WriterProxy name="MonocleSceneWriter" class="vtkMonocleSceneWriter" label="Monocle scene">
      <Documentation short_help="Save clicks with their curves and labels as a Monocle scene file (.monocle.json).">
        Writes the output of Monocle Clicks (or the Seeds output of the Monocle Scene Reader):
        one curve per CurveId with its Label, PartId and Partner (docs/scene-format.md). The
        photo, parameters, parts and drawn curves come from the base scene (field array
        SceneJSON; clicks with a drawn curve's CurveId replace it) or else from Photo File Name.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="curve_ids" attribute_type="point" number_of_components="1"/>
        <Documentation>Clicks with point arrays CurveId, Label, PartId, Partner (Monocle Clicks).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The scene file to write (.monocle.json).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PhotoFileName" command="SetPhotoFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The photo, when the clicks have no base scene (or to point the scene at another photo); written relative to the scene's folder when inside it.</Documentation>
        <Hints>
          <FileChooser extensions="png jpg jpeg" file_description="Photo"/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <!-- .json is also the NURBS writer's, which ParaView picks first for data it accepts
             (by proxy name); its input domain leaves it out for clicks (no cell arrays) -->
        <WriterFactory extensions="json" file_description="Monocle scene"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
