<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- §3: vtkMonocleNurbsFit -->
    <SourceProxy name="MonocleNurbsFit" class="vtkMonocleNurbsFit" label="NURBS Fit">
      <Documentation
        long_help="Every polyline becomes a compact NURBS curve within tolerance (§3 of François and Medioni)."
        short_help="Fit NURBS curves to polylines such as traced edges.">
        Each input polyline (e.g. the Edges of Edge Tracer) is fitted with a NURBS curve of the
        given Order. In Tolerance mode every input point is guaranteed within Tolerance of its
        curve with as few control points as found; in Fixed Count mode the control-point count
        is the paper's (the vertices of a polygonal approximation at Tolerance). Output 0 holds
        the curves sampled as polylines with cell arrays Order, NumberOfControlPoints,
        PolygonControlPoints, MaxError, RmsError, Closed, KnotOffset, ControlPointOffset (into
        the field arrays Knots, Weights, ControlPoints) and the input cell data; output 1 holds
        the control polygons.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Polylines in the XY plane, e.g. the edges of Edge Tracer.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Order" command="SetOrder" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="2" max="10"/>
        <Documentation>Order d of the curves (degree d - 1); the paper uses 3.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="10.0"/>
        <Documentation>Largest distance from an input point to its curve, in world units (pixels for a photo of spacing 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FitMode" command="SetFitMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tolerance"/>
          <Entry value="1" text="Fixed Count"/>
        </EnumerationDomain>
        <Documentation>Tolerance guarantees the bound with few control points; Fixed Count is the paper's method, with its errors reported.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Parameterization" command="SetParameterization" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Chord Length"/>
          <Entry value="1" text="Centripetal"/>
        </EnumerationDomain>
        <Documentation>How the input points are given curve parameters.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerSpan" command="SetSamplesPerSpan" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Documentation>Points per knot span of the sampled curves of output 0.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Fit">
        <Property name="Order"/>
        <Property name="Tolerance"/>
        <Property name="FitMode"/>
        <Property name="Parameterization"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="SamplesPerSpan"/>
      </PropertyGroup>
      <OutputPort name="Curves" index="0"/>
      <OutputPort name="ControlPolygons" index="1"/>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <!-- NURBS curves from free-form OBJ or JSON -->
    <SourceProxy name="MonocleNurbsReader" class="vtkMonocleNurbsReader" label="Monocle NURBS Reader">
      <Documentation short_help="Read NURBS curves (free-form OBJ or Monocle JSON)."
        long_help="Reads NURBS curves written by NURBS Fit (or any free-form OBJ B-spline curves).">
        Outputs the curves sampled as polylines with the arrays of NURBS Fit, and their control
        polygons. The file's extension picks the format: .json for Monocle's JSON, else OBJ.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .obj or .json file.</Documentation>
        <Hints>
          <FileChooser extensions="nurbs obj json" file_description="NURBS curves"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="SamplesPerSpan" command="SetSamplesPerSpan" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Documentation>Points per knot span of the sampled curves.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Curves" index="0"/>
      <OutputPort name="ControlPolygons" index="1"/>
      <Hints>
        <ReaderFactory extensions="nurbs" file_description="Monocle NURBS curves"/>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <!-- NURBS curves to free-form OBJ or JSON -->
    <WriterProxy name="MonocleNurbsWriter" class="vtkMonocleNurbsWriter" label="Monocle NURBS curves">
      <Documentation short_help="Write the NURBS curves of NURBS Fit as free-form OBJ (.nurbs) or JSON.">
        Writes the exact curves (not their samples) described by the arrays of NURBS Fit's
        Curves output: a .json name gives Monocle's JSON, a .nurbs name free-form OBJ (save as
        .nurbs and rename to .obj if another program wants that extension; .obj itself is left
        to ParaView's OBJ writer, for any polydata).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <!-- NURBS curves carry cell arrays (Order, NumberOfControlPoints...): data without any,
             such as Monocle Clicks, is left to the scene writer under .json -->
        <InputArrayDomain name="nurbs_cells" attribute_type="cell" number_of_components="1"/>
        <Documentation>The Curves output of NURBS Fit (or of the Monocle NURBS Reader).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .obj or .json file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <!-- Not "obj": ParaView picks the first writer (by proxy name) whose extension and
             input domain match, and a domain cannot ask for named arrays, so an "obj" here took
             Save Data as .obj of every polydata away from ParaView's OBJ writer. A .nurbs file
             is free-form OBJ (the writer writes OBJ for any name but .json). -->
        <WriterFactory extensions="nurbs json" file_description="Monocle NURBS curves"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
