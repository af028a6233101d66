<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
  </ProxyGroup>
</ServerManagerConfiguration>
