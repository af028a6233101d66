<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- §2.1: vtkMonocleSaliency -->
    <SourceProxy name="MonocleSaliency" class="vtkMonocleSaliency" label="Saliency">
      <Documentation
        long_help="Tensor-voting saliency of a photo (§2.1 of François and Medioni): curve and junction maps computed once per image."
        short_help="Tensor-voting curve and junction saliency of a photo.">
        Edge pixels from a Canny detector vote with Franken's steerable tensor-voting field of
        scale Scale (pixels). The output image has the float point arrays Lambda1 and Lambda2
        (eigenvalues of the voted tensor), Orientation (tangent angle of the curve through the
        pixel, radians in [0, pi)), CurveSaliency (Lambda1 - Lambda2, whose crest lines are the
        curves) and JunctionSaliency (Lambda1 Lambda2 / (Lambda1 + Lambda2)^2, maximal at
        junctions). A long straight edge scores CurveSaliency of about 1. The image can be
        split into pieces (parallel pvserver, streaming): each piece asks for a ghost margin of
        input and gives the same field as the whole image.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
        <Documentation>A 2-D photo: grey, grey+alpha, RGB or RGBA point or cell scalars of any type (ParaView opens PNG and JPEG files with the GDAL reader, one cell per pixel).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Photo Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array holding the photo's pixels.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="2.5">
        <DoubleRangeDomain name="range" min="0.5" max="200.0"/>
        <Documentation>Sigma of the voting field in pixels. Larger scales bridge larger gaps and smooth more; votes reach ceil(3 sigma) pixels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AngularExponent" command="SetAngularExponent" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>n in the angular profile cos^(2n) of the stick voting field: higher is more selective in direction.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LowThreshold" command="SetLowThreshold" number_of_elements="1" default_values="0.15">
        <DoubleRangeDomain name="range" min="0.0" max="6.0"/>
        <Documentation>Canny low threshold on the Sobel gradient magnitude of the grey image scaled to [0, 1] (a unit step gives 4).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HighThreshold" command="SetHighThreshold" number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0.0" max="6.0"/>
        <Documentation>Canny high threshold. Equal to LowThreshold, hysteresis is off and the detector is local, so parallel pieces need less input.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DerivativeScale" command="SetDerivativeScale" number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0.0" max="20.0"/>
        <Documentation>Sigma in pixels of the Gaussian derivative the edge tokens are found with (0: the 3x3 Sobel gradient of the unblurred photo). The blur keeps fine texture from outvoting the boundaries of regions.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TokenTangentWeight" command="SetTokenTangentWeight" number_of_elements="1" default_values="100.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0"/>
        <Documentation>Weight of the edge tokens' own tangents in the Orientation output near them (0: the voted tangent alone). 100 with DerivativeScale 2 brings straight edges at small angles to the rows within a degree; the saliencies are unchanged.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContrastReference" command="SetContrastReference" number_of_elements="1" default_values="0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="6.0"/>
        <Documentation>Low-contrast photos: with hysteresis, both thresholds are scaled by clamp(C / ContrastReference, 0.1, 1), C the 99th percentile of the photo's gradient magnitude, so that a photo whose strongest edges are faint still gives edges. 0 keeps the thresholds absolute.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VotingMethod" command="SetVotingMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Direct"/>
          <Entry value="2" text="Fourier"/>
        </EnumerationDomain>
        <Documentation>Automatic picks the faster of Direct (scatter, cost grows with edges and sigma squared) and Fourier (FFT convolutions, cost independent of sigma). Both compute the same field.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads used for voting; 0 uses every core. The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfPixels" command="SetMaximumNumberOfPixels" number_of_elements="1" default_values="67108864" panel_visibility="advanced">
        <Documentation>Largest accepted image, in pixels; larger inputs are refused with an error.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Voting">
        <Property name="Scale"/>
        <Property name="AngularExponent"/>
        <Property name="VotingMethod"/>
      </PropertyGroup>
      <PropertyGroup label="Edge tokens">
        <Property name="SelectInputScalars"/>
        <Property name="LowThreshold"/>
        <Property name="HighThreshold"/>
        <Property name="DerivativeScale"/>
        <Property name="TokenTangentWeight"/>
        <Property name="ContrastReference"/>
      </PropertyGroup>
      <PropertyGroup label="Resources">
        <Property name="NumberOfThreads"/>
        <Property name="MaximumNumberOfPixels"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
    <!-- §2.2–2.3: vtkMonocleEdgeTracer -->
    <SourceProxy name="MonocleEdgeTracer" class="vtkMonocleEdgeTracer" label="Edge Tracer">
      <Documentation
        long_help="Coarse clicks become edges traced along the saliency crest to their junctions (§2.2–2.3 of François and Medioni)."
        short_help="Trace edges from coarse clicks on a saliency image.">
        Each seed point (in the image's world coordinates) snaps to the nearest crest of
        CurveSaliency within Search Radius pixels and the edge is grown both ways along the
        crest until it ends or meets a junction. The same edge comes out whichever point of it
        was clicked. Output 0 has one polyline per edge (point arrays Tangent, Saliency,
        PixelIndex; cell arrays SeedId, Closed, MeanSaliency, StartJunction, EndJunction;
        field arrays SeedEdgeIds, RefusedSeedIds, RefusedSeedReasons); output 1 has the
        junctions where edges stop (NumberOfEdges, EdgeIds, JunctionSaliency), shared by the
        edges that end there. Seeds far from any edge are refused with a reason. Seeds come
        from the Seeds input, the Seed Points list (x y pairs) and the Seed Clicks, which the
        render view's poly-line widget places and drags on the photo (Seed Click Curve Ids
        groups them into curves); a seed's id is its index in that order.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="saliency" attribute_type="any" number_of_components="1"/>
        <Documentation>The output of Saliency (arrays CurveSaliency, Lambda1, Orientation, JunctionSaliency).</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional seed points (any point set, e.g. a Point Source or picked points), in world coordinates; they come before the Seed Points list.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SeedPoints" label="Seed Points" command="AddSeedPoint"
                            clean_command="RemoveAllSeedPoints" repeat_command="1"
                            number_of_elements_per_command="2" use_index="0"
                            number_of_elements="0" default_values="none">
        <Documentation>Clicks as x y pairs in the image's world coordinates.</Documentation>
      </DoubleVectorProperty>
      <!-- the handles of ParaView's poly-line widget (three components per point); empty to
           start with, so that pipelines without clicks trace what they did -->
      <DoubleVectorProperty name="SeedClicks" label="Seed Clicks" command="SetSeedClick"
                            set_number_command="SetNumberOfSeedClicks" repeat_command="1"
                            use_index="1" number_of_elements_per_command="3"
                            number_of_elements="0" default_values="none">
        <Documentation>Clicks placed and dragged on the photo in the render view: x y z in the image's world coordinates (z is ignored), traced after the Seeds input and the Seed Points. Press + under the table to put down the first click, tick Show Spline, drag a handle onto an edge, Alt+Click to add a click beyond the selected end click, Ctrl+Click to insert one, Shift+Click to remove one, P to put the selected click under the cursor; Apply traces them.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeedClickCurveIds" label="Seed Click Curve Ids"
                         command="SetSeedClickCurveId" set_number_command="SetNumberOfSeedClickCurveIds"
                         repeat_command="1" use_index="1" number_of_elements_per_command="1"
                         number_of_elements="0" default_values="none">
        <Documentation>The CurveId of each seed click, in click order: clicks sharing a CurveId (0 or more) are one curve (see Ends At Clicks); a click beyond the list, or with −1, is a curve of its own.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SearchRadius" command="SetSearchRadius" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="0.5" max="100.0"/>
        <Documentation>Largest distance in pixels between a click and its edge; farther clicks are refused.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSaliency" command="SetMinimumSaliency" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="5.0"/>
        <Documentation>CurveSaliency an edge pixel needs; a clear straight edge scores about 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JunctionThreshold" command="SetJunctionThreshold" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="0.25"/>
        <Documentation>JunctionSaliency (at most 0.25) at which an edge stops.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JunctionMinimumLambda2" command="SetJunctionMinimumLambda2" number_of_elements="1" default_values="0.15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="5.0"/>
        <Documentation>Second eigenvalue a junction needs: the junction map alone is also high beside curves.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JunctionRadius" command="SetJunctionRadius" number_of_elements="1" default_values="3.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="20.0"/>
        <Documentation>Pixels within which a junction's position is refined and nearby junctions are merged.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumLength" command="SetMaximumLength" number_of_elements="1" default_values="200000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2"/>
        <Documentation>Points of one edge, at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BridgeLength" command="SetBridgeLength" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>Pixels a stop may be crossed to a smooth continuation: 0 (the paper) stops an edge at every junction; 8 lets it go on through junctions where it continues smoothly (the bar of a T, an X, a textured edge).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BridgeAngle" command="SetBridgeAngle" number_of_elements="1" default_values="20.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.0" max="60.0"/>
        <Documentation>Degrees a continuation may deviate from the edge's course (with Bridge Length above 0).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumEdgeLength" command="SetMinimumEdgeLength" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>Points a one-click edge should have: when the nearest crest traces fewer, the next nearest crests within the search radius are tried.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FollowCorners" command="SetFollowCorners" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With Bridge Length above 0, edges also go on round corners where exactly one crest branch leaves the stop (a region's whole outline).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EndsAtClicks" command="SetEndsAtClicks" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Seeds with a CurveId array: a curve of several clicks ends at its first and last clicks (the live wire between them) instead of growing on to its junctions.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Edges" index="0"/>
      <OutputPort name="Junctions" index="1"/>
      <PropertyGroup label="Seeds">
        <Property name="Seeds"/>
        <Property name="SeedPoints"/>
        <Property name="SearchRadius"/>
      </PropertyGroup>
      <PropertyGroup label="Seed Clicks" panel_widget="InteractivePolyLine">
        <Property name="SeedClicks" function="HandlePositions"/>
      </PropertyGroup>
      <PropertyGroup label="Seed click curves">
        <Property name="SeedClickCurveIds"/>
      </PropertyGroup>
      <PropertyGroup label="Edges and junctions">
        <Property name="MinimumSaliency"/>
        <Property name="JunctionThreshold"/>
        <Property name="JunctionMinimumLambda2"/>
        <Property name="JunctionRadius"/>
        <Property name="MaximumLength"/>
        <Property name="BridgeLength"/>
        <Property name="BridgeAngle"/>
        <Property name="MinimumEdgeLength"/>
        <Property name="FollowCorners"/>
        <Property name="EndsAtClicks"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Monocle"/>
      </Hints>
    </SourceProxy>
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
