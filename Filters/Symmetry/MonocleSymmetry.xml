<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- §4.2 bilateral symmetry -->
    <SourceProxy name="MonocleSymmetricSurfaces" class="vtkMonocleSymmetricSurfaces" label="Symmetric Surfaces">
      <Documentation
        long_help="Pairs of bilaterally symmetric edges become textured 3-D surfaces, the occluded half mirrored in (§4.2 of François and Medioni)."
        short_help="Reconstruct a bilaterally symmetric object from labelled NURBS curves.">
        Input: the NURBS curves of NURBS Fit with cell arrays Label (3 symmetric, 4 surface
        boundary), Partner and CurveId and field array Surfaces — or the same relations given
        here (Surface Curves, Symmetric Pairs). Optional Photo: for TextureCoordinates. Outputs:
        the surfaces (Normals, TextureCoordinates, SurfaceId, Mirrored; field arrays
        SymmetryDirection, DirectionResidual, PlaneAngle) and the 3-D edges (CurveId, Occluded).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Labelled NURBS curves.</Documentation>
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
      <IntVectorProperty name="EstimateSymmetryDirection" command="SetEstimateSymmetryDirection" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Estimate the symmetry direction from the symmetric pairs (on), or use Symmetry Direction (off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SymmetryDirection" command="SetSymmetryDirection" number_of_elements="2" default_values="1 0">
        <Documentation>The symmetry direction in the image (world x, y; any length), used when it is not estimated. Its sign chooses between the two depth interpretations: it points from the hidden half of the object to the visible half (the curve of a pair it points to is in front of the symmetry plane). Estimated, the sign is the one that puts the surfaces whose mirror is hidden in front.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="EstimateSymmetryDirection" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlaneAngle" command="SetPlaneAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="1" max="89"/>
        <Documentation>The symmetry plane's angle to the image plane, degrees: the model's aspect ratio along and across the plane (the paper fixes 45).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlipDepth" command="SetFlipDepth" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>The other depth interpretation (the object turned inside out in depth).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthOffset" command="SetDepthOffset" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>The symmetry plane's depth at the image origin (free under orthography).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Closed" command="SetClosed" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also build the hidden faces that are their own mirror image (a house's back gable and floor, a car's rear and floor), so that the model is a closed, consistently oriented surface: every edge shared by exactly two triangles (point array ModelVertexId, cell array Closing). An error when the surfaces given cannot be closed so.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Samples" command="SetSamples" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="8" max="5000"/>
        <Documentation>Points sampled on each curve for the correspondences.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Camera" command="SetCamera" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Orthographic"/>
          <Entry value="1" text="Perspective"/>
        </EnumerationDomain>
        <Documentation>The camera the photo was taken with (issue 18): orthographic, the paper's model, or perspective — a pinhole at the origin looking down −z with the FocalLength below and the principal point at the photo's centre (Python: SetPrincipalPoint). Under perspective the symmetry plane comes from the vanishing point of the lines joining symmetric ends (found from the pairs; Python: SetVanishingPoint), so PlaneAngle and SymmetryDirection are not used, and FlipDepth, DepthOffset and a given direction are refused; field data VanishingPoint and SymmetryPlaneNormal report it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FocalLength" command="SetFocalLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Perspective only: the focal length in pixels (a 35 mm-equivalent f35 is f35 × the photo's diagonal in pixels / 43.27 mm); 0 is refused under perspective.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SurfaceCurves" command="AddSurfaceCurve" clean_command="RemoveAllSurfaceCurves"
        repeat_command="1" number_of_elements_per_command="2" number_of_elements="0" use_index="0">
        <Documentation>Pairs (SurfaceId, CurveId): the curves bounding each surface, added to the input's field array Surfaces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SymmetricPairs" command="AddSymmetricPair" clean_command="RemoveAllSymmetricPairs"
        repeat_command="1" number_of_elements_per_command="2" number_of_elements="0" use_index="0">
        <Documentation>Pairs (CurveId, CurveId) of symmetric curves, added to the input's Partner array.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Symmetry">
        <Property name="EstimateSymmetryDirection"/>
        <Property name="SymmetryDirection"/>
        <Property name="PlaneAngle"/>
        <Property name="FlipDepth"/>
        <Property name="DepthOffset"/>
        <Property name="Closed"/>
      </PropertyGroup>
      <PropertyGroup label="Camera">
        <Property name="Camera"/>
        <Property name="FocalLength"/>
      </PropertyGroup>
      <IntVectorProperty name="QuadricSurfaces" command="AddQuadricSurface" clean_command="RemoveAllQuadricSurfaces"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0" use_index="0" panel_visibility="advanced">
        <Documentation>SurfaceIds of curved panels, fitted as quadrics instead of planes (beyond the paper; at least six points of known depth each).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ParallelSurfaces" command="AddParallelSurface" clean_command="RemoveAllParallelSurfaces"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0" use_index="0" panel_visibility="advanced">
        <Documentation>SurfaceIds of sides parallel to the symmetry plane (a car's side, a house's long wall; beyond the paper: one point of known depth is enough).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Relations">
        <Property name="SurfaceCurves"/>
        <Property name="SymmetricPairs"/>
        <Property name="QuadricSurfaces"/>
        <Property name="ParallelSurfaces"/>
      </PropertyGroup>
      <OutputPort name="Surfaces" index="0"/>
      <OutputPort name="Edges" index="1"/>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
