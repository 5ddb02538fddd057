<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- The project's CT-like head phantom (values in HU, array "HU"); it computes only the
         extent a rank asks for, so each rank of a parallel run makes its own piece. -->
    <SourceProxy name="MedVisHeadPhantom" class="vtkMedVisParaViewHeadPhantomSource"
                 label="MedVis Head Phantom">
      <Documentation>A CT-like head phantom in Hounsfield units.</Documentation>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
                         default_values="128 128 128">
        <IntRangeDomain name="range" min="2 2 2" />
      </IntVectorProperty>
      <DoubleVectorProperty name="PhysicalSize" command="SetPhysicalSize" number_of_elements="1"
                            default_values="200">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <IntVectorProperty name="Supersampling" command="SetSupersampling" number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="8" />
      </IntVectorProperty>
      <IntVectorProperty name="SplitAcrossRanks" command="SetSplitAcrossRanks"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>On: each rank makes its own piece. Off: rank 0 makes the whole volume (a
        reference that goes through the same parallel compositing).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <!-- The project's DICOM series reader (Modules/DICOMSeries, DCMTK): a folder of one series'
         slices, sorted, measured, oriented and rescaled (array "DICOMImage", HU for CT). It
         cuts ParaView's piece requests into slabs of whole slices (SlabPieces): each rank of a
         parallel run decodes only the files of its piece's slices (ghost slices included). -->
    <SourceProxy name="MedVisDICOMSeriesReader" class="vtkMedVisDICOMSeriesReader"
                 label="MedVis DICOM Series Reader">
      <Documentation>A DICOM image series (a folder of slices) read by MedVis' DCMTK-based reader,
      piece by piece in parallel.</Documentation>
      <StringVectorProperty name="DirectoryName" command="SetDirectoryName"
                            number_of_elements="1">
        <FileListDomain name="files" />
        <Documentation>The folder of the series' files.</Documentation>
        <!-- No UseDirectoryName hint (a folder chooser for the panel's browse button): with it,
             File > Open on a folder would give the reader the folder's parent
             (pqObjectBuilder::createReader takes the path's directory part for such a
             property), as ParaView's own folder readers (Fides) do not have it either. -->
      </StringVectorProperty>
      <IntVectorProperty name="SeriesIndex" command="SetSeriesIndex" number_of_elements="1"
                         default_values="-1" panel_visibility="advanced">
        <Documentation>Which series of the folder (-1, the default: the one with the most
        slices).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlabPieces" command="SetSlabPieces" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>On: each rank's piece is a slab of whole slices (it decodes only its own
        slices and its ghost slices). Off: ParaView's block split (a series wider than it is
        long is cut in-plane, and every rank decodes every file).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ParallelDecode" command="SetParallelDecode"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Decode slices on several threads (of this process).</Documentation>
      </IntVectorProperty>
      <Hints>
        <!-- File > Open (and paraview.simple.OpenDataFile) on a folder: ParaView 5.11's reader
             factory offers readers whose hint says is_directory="1" for folders only, and
             checks the name first (extensions or filename_patterns); a DICOM series' folder
             has no extension, so the pattern takes any name and the reader's CanReadFile
             decides (a DICOM file among the folder's first files). -->
        <ReaderFactory is_directory="1" filename_patterns="*"
                       file_description="MedVis DICOM series (a folder of slices)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <!-- ParaView's image volume representation with vtkMedVisRaycastMapper as its mapper: every
         property of UniformGridVolumeRepresentation (colour and opacity functions, shading,
         isosurface values, cropping), and the mapper's own settings below. -->
    <RepresentationProxy name="MedVisVolumeRepresentation"
                         class="vtkMedVisVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>Image data drawn by MedVis' own GLSL raycaster (vtkMedVisRaycastMapper).</Documentation>
      <DoubleVectorProperty name="MedVisWindow" command="SetMedVisWindow"
                            number_of_elements="2" default_values="0 0">
        <DoubleRangeDomain name="range" />
        <Documentation>The window [lo, hi] in data values: the colour and opacity functions
        span it. lo &gt;= hi: the window is the functions' own range.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MedVisBelowWindowOpacity" command="SetMedVisBelowWindowOpacity"
                            number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1" max="1" />
        <Documentation>Opacity of values below the window; negative: unset (the function's
        first entry).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MedVisAboveWindowOpacity" command="SetMedVisAboveWindowOpacity"
                            number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1" max="1" />
        <Documentation>Opacity of values above the window; negative: unset.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MedVisBelowWindowColor" command="SetMedVisBelowWindowColor"
                            number_of_elements="3" default_values="-1 0 0">
        <DoubleRangeDomain name="range" />
        <Documentation>Colour of values below the window; a negative red: unset.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MedVisAboveWindowColor" command="SetMedVisAboveWindowColor"
                            number_of_elements="3" default_values="-1 0 0">
        <DoubleRangeDomain name="range" />
        <Documentation>Colour of values above the window; a negative red: unset.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="MedVisPieceImagePrefix" command="SetMedVisPieceImagePrefix"
                            number_of_elements="1" default_values="" panel_visibility="never">
        <Documentation>Test hook: each rank saves what it drew to PREFIX-rankN.png (and the
        piece's bounds to PREFIX-rankN.txt); empty: nothing is saved.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MedVisPresetNames" command="GetMedVisPresetNames"
                            information_only="1">
        <StringArrayHelper />
        <Documentation>"None", then the project's built-in presets.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MedVisPreset" command="SetMedVisPreset"
                            number_of_elements="1" default_values="None">
        <StringListDomain name="list">
          <RequiredProperties>
            <Property name="MedVisPresetNames" function="ArrayList" />
          </RequiredProperties>
        </StringListDomain>
        <Documentation>A preset of the project's library (Presets/*.json: docs/PRESETS.md): its
        colour and opacity functions, interpolation and unit distance replace ParaView's colour
        map and opacity function for this representation, and its default window is the window
        while MedVisWindow is unset. None: ParaView's functions.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MedVisBlendMode" command="SetMedVisBlendMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Composite" value="0" />
          <Entry text="Maximum Intensity" value="1" />
          <Entry text="Minimum Intensity" value="2" />
          <Entry text="Average Intensity" value="3" />
          <Entry text="Additive" value="4" />
          <Entry text="Isosurface" value="5" />
          <Entry text="DRR" value="32" />
        </EnumerationDomain>
        <Documentation>How samples along a ray combine. With more than one rank, Composite
        and Isosurface are composited with "over", Maximum and Minimum Intensity by depth (then
        alone in the view: refused beside other visible objects); Average Intensity, Additive
        and DRR are refused.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MedVisMuWater" command="SetMedVisMuWater"
                            number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>DRR: attenuation of water per world unit.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MedVisSampleDistance" command="SetMedVisSampleDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distance between samples along a ray in world units; 0: the smallest
        voxel spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MedVisEmptySpaceSkipping" command="SetMedVisEmptySpaceSkipping"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Leap over bricks that cannot change the pixel (the picture does not
        change).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MedVisJittering" command="SetMedVisJittering"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Jittered ray starts: fine noise instead of wood-grain banding.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MedVisClipPlanes" command="AddMedVisClipPlane"
                            clean_command="RemoveAllMedVisClipPlanes" repeat_command="1"
                            number_of_elements_per_command="6" number_of_elements="0"
                            use_index="0">
        <DoubleRangeDomain name="range" />
        <Documentation>Clip planes in world coordinates, six numbers each: origin x y z,
        normal x y z.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MedVisClippingMode" command="SetMedVisClippingMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Keep" value="0" />
          <Entry text="Cut Away" value="1" />
        </EnumerationDomain>
        <Documentation>Keep: the side every plane's normal points to. Cut Away: the convex region
        the planes bound is removed.</Documentation>
      </IntVectorProperty>
      <!-- End of MedVisVolumeRepresentation -->
    </RepresentationProxy>

    <!-- "MedVis Volume" in the representation list of image data. -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="MedVisVolume" text="MedVis Volume" />
      <SubProxy>
        <Proxy name="MedVisVolume" proxygroup="representations"
               proxyname="MedVisVolumeRepresentation" />
        <!-- The colour and opacity functions, shading and the rest are ParaView's Volume's. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="MedVis Volume">
            <Property name="MedVisWindow" />
            <Property name="MedVisBelowWindowOpacity" panel_visibility="advanced" />
            <Property name="MedVisAboveWindowOpacity" panel_visibility="advanced" />
            <Property name="MedVisBelowWindowColor" panel_visibility="advanced" />
            <Property name="MedVisAboveWindowColor" panel_visibility="advanced" />
            <Property name="MedVisPresetNames" />
            <Property name="MedVisPreset" />
            <Property name="MedVisBlendMode" />
            <Property name="MedVisMuWater" panel_visibility="advanced" />
            <Property name="MedVisSampleDistance" />
            <Property name="MedVisEmptySpaceSkipping" panel_visibility="advanced" />
            <Property name="MedVisJittering" />
            <Property name="MedVisClipPlanes" />
            <Property name="MedVisClippingMode" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="MedVis Volume" />
            </Hints>
          </PropertyGroup>
          <Property name="MedVisPieceImagePrefix" panel_visibility="never" />
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
