<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="FlowVolumeRepresentation"
      class="vtkFlowVolumeRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations"
      base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation short_help="Flow volume smoke.">
        Draws the tetrahedra of a flow volume as semi-transparent smoke of one
        colour with FlowVolumes' mapper: unsorted projected tetrahedra, exact
        per-pixel thickness, hidden by opaque geometry. No scalar array is needed.
      </Documentation>
      <DoubleVectorProperty name="SmokeColor" command="SetSmokeColor"
        number_of_elements="3" default_values="1.0 0.6 0.2" label="Smoke Color"
        panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>The one colour of the smoke.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Representation" value="Flow Volume"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tau" command="SetTau" number_of_elements="1"
        default_values="0" label="Smoke Opacity (tau)">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Differential opacity per unit length: a ray through a thickness l of smoke keeps exp(-tau l) of the light behind it. 0 (the default): automatic, Seed Optical Depth across the seed's diameter (tau = Seed Optical Depth / SeedDiameter of the filter's field data), so the smoke shows whatever the data's units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeedOpticalDepth" command="SetSeedOpticalDepth"
        number_of_elements="1" default_values="2" label="Seed Optical Depth"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation>With Smoke Opacity 0: the optical depth across the seed's diameter (2: a ray across the seed keeps exp(-2), 14%, of the light behind it).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CompositeMode" command="SetCompositeMode"
        number_of_elements="1" default_values="2" label="Smoke Compositing">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Exact"/>
          <Entry value="1" text="ExpTexture"/>
          <Entry value="0" text="LinearAlpha"/>
        </EnumerationDomain>
        <Documentation>Exact: optical depth in a float target, resolved once (no 8-bit round-off). ExpTexture and LinearAlpha: the paper's 8-bit methods (textured, untextured), kept to compare.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Compressible" command="SetCompressible"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply tau by the cell array DensityScale (the filter's density scale: pre-image volume over volume, for compressible flow).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Puffs" command="SetPuffs" number_of_elements="1"
        default_values="0" label="Smoke Puffs">
        <BooleanDomain name="bool"/>
        <Documentation>Intermittent smoke: a tet of layer n is drawn when fract((n - phase) / period) is below the duty cycle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PuffPeriod" command="SetPuffPeriod"
        number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Puffs" value="1"/>
        </Hints>
        <Documentation>Layers from one puff to the next.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PuffDutyCycle" command="SetPuffDutyCycle"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Puffs" value="1"/>
        </Hints>
        <Documentation>Fraction of each period with smoke.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PuffPhase" command="SetPuffPhase"
        number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Puffs" value="1"/>
        </Hints>
        <Documentation>Phase of the puffs at time 0, in layers.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PuffSpeed" command="SetPuffSpeed"
        number_of_elements="1" default_values="10">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Puffs" value="1"/>
        </Hints>
        <Documentation>Layers the puffs advance per unit of animation time (0: still). The default moves them one period (10 layers) over ParaView's default animation (time 0 to 1), with Play, without re-executing the filter.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GrowSmoke" command="SetGrowSmoke" number_of_elements="1"
        default_values="0" label="Grow Smoke">
        <BooleanDomain name="bool"/>
        <Documentation>Growing smoke: show only the part of the flow volume released at most G = Growth Start + Growth Speed x (animation time) before (the point array Time, absolute: upstream halves grow from the seed too). The front is exact inside each tet in the Exact mode. Changing the time runs no filter and uploads nothing.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GrowthStart" command="SetGrowthStart"
        number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="GrowSmoke" value="1"/>
        </Hints>
        <Documentation>The growth time G at animation time 0, in Growth Units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrowthSpeed" command="SetGrowthSpeed"
        number_of_elements="1" default_values="1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="GrowSmoke" value="1"/>
        </Hints>
        <Documentation>How much G grows per unit of animation time, in Growth Units. The default (1, in fractions of the largest Time) grows the whole flow volume over ParaView's default animation (time 0 to 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GrowthUnits" command="SetGrowthUnits"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fraction Of Largest Time"/>
          <Entry value="1" text="Time"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="GrowSmoke" value="1"/>
        </Hints>
        <Documentation>Units of Growth Start and Growth Speed: fractions of the largest |Time| of the shown data (in parallel, of each process's part), or the Time array's own units.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SuspendWhileInteracting" command="SetSuspendWhileInteracting"
        number_of_elements="1" default_values="0" label="Suspend Smoke While Interacting"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Draw no smoke while the camera or a widget moves (interactive renders), for big flow volumes; it comes back when the interaction ends.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="FlowVolumeRepresentation" text="Flow Volume"/>
      <SubProxy>
        <Proxy name="FlowVolumeRepresentation" proxygroup="representations"
          proxyname="FlowVolumeRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Smoke">
            <Property name="SmokeColor"/>
            <Property name="Tau"/>
            <Property name="SeedOpticalDepth"/>
            <Property name="CompositeMode"/>
            <Property name="Compressible"/>
            <Property name="Puffs"/>
            <Property name="PuffPeriod"/>
            <Property name="PuffDutyCycle"/>
            <Property name="PuffPhase"/>
            <Property name="PuffSpeed"/>
            <Property name="GrowSmoke"/>
            <Property name="GrowthStart"/>
            <Property name="GrowthSpeed"/>
            <Property name="GrowthUnits"/>
            <Property name="SuspendWhileInteracting"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Flow Volume"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
