<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- §4.1 generalized cylinders: vtkMonocleGeneralizedCylinder -->
    <SourceProxy name="MonocleGeneralizedCylinder" class="vtkMonocleGeneralizedCylinder" label="Generalized Cylinder">
      <Documentation
        long_help="Labelled limb edges and a cross-section become a 3-D generalized cylinder per part (§4.1 of François and Medioni)."
        short_help="Reconstruct generalized cylinders from labelled NURBS curves.">
        Input: the NURBS curves of NURBS Fit (or of the Monocle NURBS Reader) with cell arrays
        Label (1 limb edge, 2 cross-section) and PartId; every part needs two limb edges and one
        cross-section. Optional Photo: the image, for TextureCoordinates. Output: each part's
        surface with Normals, TextureCoordinates and PartId; field arrays Axis, Radii,
        AxisPartId and Tilt (degrees between each part's axis and the viewing direction).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Labelled NURBS curves (cell arrays Label and PartId).</Documentation>
      </InputProperty>
      <InputProperty name="Photo" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>The photo, for texture coordinates (optional).</Documentation>
      </InputProperty>
      <IntVectorProperty name="RingResolution" command="SetRingResolution" number_of_elements="1" default_values="36">
        <IntRangeDomain name="range" min="3" max="720"/>
        <Documentation>Vertices around each cross-section ring.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Samples" command="SetSamples" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="10" max="5000"/>
        <Documentation>Samples of the smooth local symmetry and of the cross-section.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlipDepth" command="SetFlipDepth" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Turn the depth over: the axis runs away from the viewer instead of towards it (the orthographic ambiguity).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthOffset" command="SetDepthOffset" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>z of each part's first axis point (the depth is free under orthography).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Capping" command="SetCapping" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Close both ends of each part.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MirrorBackTexture" command="SetMirrorBackTexture" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Back-facing vertices take the texture of their mirror image through the plane of the axis and the limbs (the photo never saw them), instead of the pixel in front of them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Camera" command="SetCamera" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Orthographic"/>
          <Entry value="1" text="Perspective"/>
        </EnumerationDomain>
        <Documentation>The camera the photo was taken with (issue 18): orthographic, the paper's model, or perspective — a pinhole at the origin looking down −z with the FocalLength below and the principal point at the photo's centre (Python: SetPrincipalPoint). Under perspective each part has a straight axis and circular sections, and FlipDepth, DepthOffset and Attachments are refused.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FocalLength" command="SetFocalLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Perspective only: the focal length in pixels (a 35 mm-equivalent f35 is f35 × the photo's diagonal in pixels / 43.27 mm); 0 is refused under perspective.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Attachments" command="AddAttachment" clean_command="RemoveAllAttachments"
        repeat_command="1" number_of_elements_per_command="2" number_of_elements="0" use_index="0">
        <Documentation>The part graph: pairs (child PartId, parent PartId), e.g. a mug's handle attached to its body; each attached part is moved in depth so that its joint lies on its parent. Added to the curves' field data Attachments.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Mesh">
        <Property name="RingResolution"/>
        <Property name="Samples"/>
        <Property name="Capping"/>
      </PropertyGroup>
      <PropertyGroup label="Depth and texture">
        <Property name="FlipDepth"/>
        <Property name="DepthOffset"/>
        <Property name="MirrorBackTexture"/>
      </PropertyGroup>
      <PropertyGroup label="Parts">
        <Property name="Attachments"/>
      </PropertyGroup>
      <PropertyGroup label="Camera">
        <Property name="Camera"/>
        <Property name="FocalLength"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
