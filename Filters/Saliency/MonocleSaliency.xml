<!-- The ParaView plug-in's proxies of this section (Plugin/Monocle/CMakeLists.txt gathers
     every Filters/<Section>/Monocle<Section>.xml into the plug-in Monocle). -->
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
  </ProxyGroup>
</ServerManagerConfiguration>
