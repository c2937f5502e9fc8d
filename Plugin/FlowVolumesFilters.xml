<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FlowVolume" class="vtkFlowVolumeFilter" label="Flow Volume">
      <Documentation
        long_help="Advects a seed polygon through a steady vector field into a flow volume: a conforming mesh of tetrahedra between the time surfaces S_n (Max, Becker, Crawfis, Visualization '93)."
        short_help="Flow volume of a seed polygon.">
        The seed S0, a regular polygon turned normal to the flow (or the polygons of a
        seed source), is integrated in time, dx/dt = v(x): every vertex of the surface
        S_n sits at exactly t = n TimeStep. Each layer between S_n and S_n+1 is split into
        prisms and each prism into three tetrahedra whose diagonals agree with their
        neighbours'. Edges that grow too long or bend too much are split, and the layer
        below is bisected with them, so the mesh stays conforming. Output: point arrays
        Time, StepIndex and VertexState; cell arrays StepIndex, Volume and DensityScale
        (the compressible-flow opacity scale); field data with counts of what happened.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any-except-field" number_of_components="3"/>
        <Documentation>The vector field: any dataset or composite dataset with 3-component point or cell vectors.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Vectors" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" label="Vectors">
        <FlowVolumeVectorsDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </FlowVolumeVectorsDomain>
        <Documentation>The velocity: point vectors are interpolated, cell vectors are constant in each cell. The default is an array whose name says it is a velocity (Velocity, velocity, U, V, vel, MeanVelocity, ...), else one whose name says nothing either way (the active vectors first), and only then one named as something else (Momentum, Normals, Vorticity, a gradient, a displacement, a force, ...). When the vectors followed are named as something else than a velocity, the filter warns and names the array named as a velocity if there is one.</Documentation>
      </StringVectorProperty>
      <InputProperty name="Source" command="SetSourceConnection" label="Seed Source">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="flowvolumes_seed_sources" name="SeedPlane"/>
        </ProxyListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="1"/>
        </Hints>
        <Documentation>The seed source when Seed Type is Source: a plane (a quadrilateral grid with Origin, Point1, Point2 and resolution) whose polygons are triangulated, as Stream Tracer offers point and line seeds.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SeedType" command="SetSeedType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Polygon"/>
          <Entry value="1" text="Source"/>
        </EnumerationDomain>
        <Documentation>Polygon: the built-in regular polygon below. Source: the polygons of the Seed Source input.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedCenter" command="SetSeedCenter" number_of_elements="3" default_values="0 0 0" label="Seed Center">
        <BoundsDomain name="range" default_mode="mid" mode="normal">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Centre of the seed polygon (defaults to the centre of the field).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeedNormal" command="SetSeedNormal" number_of_elements="3" default_values="0 0 1" label="Seed Normal">
        <Hints>
          <!-- A text property, shown where it is the normal used: the
               polygon seed with Align Seed With Flow off (with it on, the
               flow gives the normal; this value is only the fallback where
               the velocity at the centre is unavailable). -->
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="and">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AlignSeedWithFlow" value="0"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>Normal of the seed polygon, used when Align Seed With Flow is off or the velocity at the centre is unavailable.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeedRadius" command="SetSeedRadius" number_of_elements="1" default_values="0" label="Seed Radius">
        <FlowVolumeSeedRadiusDomain name="bounds" mode="scaled_extent" scale_factor="0.05">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </FlowVolumeSeedRadiusDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
        <Documentation>Circumradius of the seed polygon (defaults to 5% of the field's largest extent; 0: that share, computed when the filter runs).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides" command="SetNumberOfSides" number_of_elements="1" default_values="24" label="Number Of Sides">
        <IntRangeDomain name="range" min="3" max="512"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
        <Documentation>Number of sides of the seed polygon, triangulated in concentric rings of near-equilateral triangles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClampSeedToBounds" command="SetClampSeedToBounds" number_of_elements="1" default_values="1" label="Clamp Seed To Bounds" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
        <Documentation>Keep the seed centre inside the field's bounding box (moved to the nearest point of it), as the paper's cursor is constrained to the domain.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlignSeedWithFlow" command="SetAlignSeedWithFlow" number_of_elements="1" default_values="1" label="Align Seed With Flow">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
        <Documentation>Turn the seed polygon normal to the flow at its centre, as the paper's cursor does.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MoveSeedIntoFlow" command="SetMoveSeedIntoFlow" number_of_elements="1" default_values="1" label="Move Seed Into Flow" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
        <Documentation>When the seed centre is outside the field, inside a solid or in still flow (speed under 1% of the field's typical speed), start the seed at the nearest point in the flow instead, with a warning that says where. A centre in the flow is kept.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1" default_values="0" label="Time Step">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Time between successive surfaces S_n and S_n+1, in the field's time unit (length / velocity). 0 (the default): automatic, chosen from the field so that the seed moves Step Fraction (1%) of the field's diagonal per step at the speed near the seed (the median speed at the seed and along short probe paths from it). The time step used is in the Information panel's field data (TimeStepUsed, with ProbeSpeed). Any value above 0 is used as it is.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepFraction" command="SetStepFraction" number_of_elements="1" default_values="0.01" label="Step Fraction" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="1"/>
        <Documentation>With Time Step 0: the fraction of the field's bounding-box diagonal the seed moves per step (0.01: 1%).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSteps" command="SetNumberOfSteps" number_of_elements="1" default_values="0" label="Number Of Steps">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Number of layers: the flow volume spans t = 0 to Number Of Steps x Time Step. 0 (the default): automatic, enough steps to cross the field's diagonal at the speed near the seed (100 with the automatic Time Step), within Maximum Tets (NumberOfStepsUsed in the field data). The slider covers 0 to 1000; the text field accepts any number (a larger number costs time and memory in proportion).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfTets" command="SetMaximumNumberOfTets" number_of_elements="1" default_values="1000000" label="Maximum Tets" panel_visibility="advanced">
        <Documentation>The work budget: no layer is started once the flow volume has this many tetrahedra (it ends there, with a warning and TetBudgetReachedAtStep in the field data); a warning comes early, as soon as the layers' growth projects past it. 0: no limit.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="IntegrationDirection" command="SetIntegrationDirection" number_of_elements="1" default_values="0" label="Integration Direction">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FORWARD"/>
          <Entry value="1" text="BACKWARD"/>
          <Entry value="2" text="BOTH"/>
        </EnumerationDomain>
        <Documentation>Forward: the flow volume downstream of the seed (t = 0 to Number Of Steps x Time Step). Backward: upstream, where the smoke came from (negative times; Time and StepIndex are negative). Both: the two joined at the seed. As Stream Tracer's Integration Direction.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeType" command="SetVolumeType" number_of_elements="1" default_values="0" label="Volume Type">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FLOW_VOLUME"/>
          <Entry value="1" text="PATH_VOLUME"/>
          <Entry value="2" text="STREAK_VOLUME"/>
        </EnumerationDomain>
        <Documentation>What the smoke shows in a time-varying field. FLOW_VOLUME: the field at the animation's time, taken as steady (as before). PATH_VOLUME: the seed released once at Start Time and carried through the unsteady field; an input with time steps (a time series, a .pvd or .series file) is read step by step from Start Time on, the field linearly interpolated in time between the two steps held, and playing the animation reuses the result. A steady input gives its flow volume. STREAK_VOLUME: the seed releases smoke every Time Step from Start Time on; at the animation's time the smoke released so far (Number Of Steps layers at most) carried to that time, the Time array its age. Playing the animation forward advances it (the work of a frame stays flat); a jump back or a change of a setting or of the input builds it again from Start Time. A time series is read only from the step before the last release to the animation's time (three steps held at most); Time Step may be at most the series' step spacing. Before Start Time the output is empty (a warning once). Forward integration only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StartTime" command="SetStartTime" number_of_elements="1" default_values="0" label="Start Time">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeType" value="0" inverse="1"/>
        </Hints>
        <Documentation>The time the seed is released at (Path Volume), or first releases smoke at (Streak Volume), in the input's time units: from the first time step to before the last.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Integrator" command="SetIntegrator" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Runge-Kutta 4"/>
          <Entry value="1" text="Dormand-Prince 5(4)"/>
        </EnumerationDomain>
        <Documentation>Runge-Kutta 4 with a fixed number of sub-steps per time step, or Dormand-Prince 5(4) with error control.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSubSteps" command="SetNumberOfSubSteps" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="0"/>
        </Hints>
        <Documentation>Runge-Kutta 4: sub-steps per time step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AbsoluteTolerance" command="SetAbsoluteTolerance" number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="1"/>
        </Hints>
        <Documentation>Dormand-Prince: absolute position tolerance, as a fraction of the field's bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeTolerance" command="SetRelativeTolerance" number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="1"/>
        </Hints>
        <Documentation>Dormand-Prince: relative tolerance, times the distance from the field's centre.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStepSize" command="SetMinimumStepSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="1"/>
        </Hints>
        <Documentation>Dormand-Prince: smallest sub-step in time units (0: 1e-10 Time Step); smaller ones are accepted above the tolerance and counted.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumStepSize" command="SetMaximumStepSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Integrator" value="1"/>
        </Hints>
        <Documentation>Dormand-Prince: largest sub-step in time units. 0 (automatic): with Use Analytic Field, steps as long as the tolerance allows, across time steps, each surface by the method's dense output; on sampled data each time step ends on its surface and sub-steps stay below Time Step (trilinear interpolation kinks at every cell face). Above 0: that cap, and dense output on any field.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSubSteps" command="SetMaximumNumberOfSubSteps" number_of_elements="1" default_values="100000" label="Maximum Sub-Steps" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Cap on the sub-steps of one vertex in one time step (either integrator); a vertex past it stops and is counted.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Refinement" command="SetRefinement" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split edges of the surfaces that grow too long or bend too much (tracked by advected midpoints).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeLength" command="SetMaximumEdgeLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Split edges longer than this. 0: the longest edge of the triangulated seed; negative: no length limit.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAngle" command="SetMaximumAngle" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Split edges whose advected midpoint bends them by more than this angle, in degrees (0: no angle test).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MidpointMethod" command="SetMidpointMethod" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Estimate"/>
          <Entry value="1" text="Re-advect"/>
        </EnumerationDomain>
        <Documentation>Midpoints of new edges: Estimate (the paper: parabola along split edges, linear across triangles) or Re-advect (integrate from the seed: exact, costlier).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfVertices" command="SetMaximumNumberOfVertices" number_of_elements="1" default_values="20000" label="Maximum Vertices" panel_visibility="advanced">
        <Documentation>Cap on the vertices of one surface S_n; refinement stops there with a warning.</Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="DropFoldedPrisms" command="SetDropFoldedPrisms" number_of_elements="1" default_values="1" label="Drop Folded Prisms" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Leave out the prisms that fold over (one of their tetrahedra is inverted). Where the surfaces lie almost along the flow, as where a seed straddles a stagnation line and its surface wraps an obstacle, straight prisms cannot follow them at any time step; a seed off the stagnation line avoids it. The field data counts them (FoldedPrisms, FoldedTets, FoldedVolume: the volume left out). Off: they are written, and InvertedTets counts their inverted tetrahedra.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeDensityScale" command="SetComputeDensityScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the cell array DensityScale: the volume of each tetrahedron's pre-image in the first layer over its own volume.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeVolume" command="SetComputeVolume" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Store the cell array Volume: each tetrahedron's |volume| (never negative, so it cannot show an inverted tetrahedron; the field data InvertedTets counts them, and Mesh Quality with Tet Quality Measure Volume gives the signed volume).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeSeedPoints" command="SetComputeSeedPoints" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Store the point array SeedPoint: each point's pre-image on the seed.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads for the integration: 0 all cores, 1 serial. With VTK's Sequential SMP backend the filter uses STDThread unless VTK_SMP_BACKEND_IN_USE is set.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseAnalyticField" command="SetUseAnalyticField" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>For accuracy studies: when the input is an Analytic Flow, evaluate its closed form instead of interpolating its samples (integration error without sampling error). Any other input is an error.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SlabThickness" command="SetSlabThickness" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>For a planar 2D field (a 2D image, a one-layer grid, a planar surface with vectors: all points in one plane, whatever its orientation): treat it as the same across a slab of this thickness centred on its plane. It is sampled at the projection onto the plane, the vectors lose their component normal to the plane (the flow stays in the slab), and outside the slab is outside the field; the output's field data holds SlabThickness, SlabNormal and SlabCenter. Keep the seed in the slab (Seed Radius at most half the thickness: the polygon is turned across the plane, along the flow). 0: off, and a field without thickness is an error that says so. Ignored, with a warning, for a 3D field; a curved surface is an error.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Seed">
        <Property name="SeedType"/>
        <Property name="Source"/>
        <Property name="NumberOfSides"/>
        <Property name="AlignSeedWithFlow"/>
        <Property name="SeedNormal"/>
        <Property name="ClampSeedToBounds"/>
        <Property name="MoveSeedIntoFlow"/>
      </PropertyGroup>
      <!-- The 3D widget is the seed: ParaView's sphere widget with the seed's
           centre and radius (the seed polygon is a disc through its centre, its vertices on a great circle);
           dragging its surface scales the seed, dragging its centre moves it.
           No normal handle: with Align Seed With Flow the flow gives the
           normal, without it Seed Normal is a text property. -->
      <PropertyGroup label="Seed Sphere" panel_widget="InteractiveSphere">
        <Property function="Center" name="SeedCenter"/>
        <Property function="Radius" name="SeedRadius"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SeedType" value="0"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Integration">
        <Property name="TimeStep"/>
        <Property name="StepFraction"/>
        <Property name="NumberOfSteps"/>
        <Property name="MaximumNumberOfTets"/>
        <Property name="IntegrationDirection"/>
        <Property name="VolumeType"/>
        <Property name="StartTime"/>
        <Property name="Integrator"/>
        <Property name="NumberOfSubSteps"/>
        <Property name="AbsoluteTolerance"/>
        <Property name="RelativeTolerance"/>
        <Property name="MinimumStepSize"/>
        <Property name="MaximumStepSize"/>
        <Property name="MaximumNumberOfSubSteps"/>
      </PropertyGroup>
      <PropertyGroup label="Refinement">
        <Property name="Refinement"/>
        <Property name="MaximumEdgeLength"/>
        <Property name="MaximumAngle"/>
        <Property name="MidpointMethod"/>
        <Property name="MaximumNumberOfVertices"/>
        <Property name="DropFoldedPrisms"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="ComputeDensityScale"/>
        <Property name="ComputeVolume"/>
        <Property name="ComputeSeedPoints"/>
        <Property name="NumberOfThreads"/>
        <Property name="UseAnalyticField"/>
      </PropertyGroup>
      <PropertyGroup label="2D Fields">
        <Property name="SlabThickness"/>
      </PropertyGroup>
      <OutputPort name="Flow Volume" index="0"/>
      <OutputPort name="Seed" index="1"/>
      <Hints>
        <ShowInMenu category="Flow Volumes"/>
        <RepresentationType view="RenderView" type="Flow Volume" port="0"/>
        <RepresentationType view="RenderView" type="Wireframe" port="1"/>
        <!-- As Stream Tracer: the field stays visible after Apply. -->
        <Visibility replace_input="0"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="flowvolumes_seed_sources">
    <!-- The Seed Source list's plane: vtkPlaneSource placed in the field.
         DummyInput is linked to the filter's Input, so the plane defaults to
         the quarter of the field's mid-height cross-section that starts at
         the field's centre. -->
    <SourceProxy name="SeedPlane" class="vtkPlaneSource" label="Plane">
      <InputProperty name="DummyInput" is_internal="1"/>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="-0.5 -0.5 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid,mid,mid">
          <RequiredProperties>
            <Property name="DummyInput" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>A corner of the plane (defaults to the centre of the field).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Point1" command="SetPoint1" number_of_elements="3" default_values="0.5 -0.5 0">
        <BoundsDomain name="range" mode="normal" default_mode="max,mid,mid">
          <RequiredProperties>
            <Property name="DummyInput" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>The end of the plane's first axis (defaults to the field's x maximum).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Point2" command="SetPoint2" number_of_elements="3" default_values="-0.5 0.5 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid,max,mid">
          <RequiredProperties>
            <Property name="DummyInput" function="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>The end of the plane's second axis (defaults to the field's y maximum).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="XResolution" command="SetXResolution" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Cells along the first axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="YResolution" command="SetYResolution" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Cells along the second axis.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ProxyList>
          <Link name="DummyInput" with_property="Input"/>
        </ProxyList>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="AnalyticFlow" class="vtkAnalyticFlowSource" label="Analytic Flow">
      <Documentation
        long_help="Samples an analytic flow on image data: steady (Crawfis' tornado, solid-body rotation, linear, ABC, Hill's vortex, uniform) or unsteady (rotation with a varying rate and axial speed, a varying strain, a 3D double gyre, an unsteady ABC flow), the unsteady ones with time steps."
        short_help="Analytic vector field on image data.">
        Point vectors "Velocity" and their magnitude "Speed" on a grid covering Model Bounds. An unsteady flow advertises Number Of Time Steps times over Time Interval (the animation shows them) and is sampled at exactly the time asked for.
      </Documentation>
      <IntVectorProperty name="FlowType" command="SetFlowType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tornado"/>
          <Entry value="1" text="Rotation"/>
          <Entry value="2" text="Linear"/>
          <Entry value="3" text="ABC"/>
          <Entry value="4" text="Hill Vortex"/>
          <Entry value="5" text="Uniform"/>
          <Entry value="6" text="Unsteady Rotation"/>
          <Entry value="7" text="Unsteady Strain"/>
          <Entry value="8" text="Double Gyre 3D"/>
          <Entry value="9" text="Unsteady ABC"/>
        </EnumerationDomain>
        <Documentation>The flow: Crawfis' tornado (unit cube), solid-body rotation about z, v = A x, the ABC flow, Hill's spherical vortex (radius 1), a uniform vector; unsteady: rotation about z at Omega (1 + Amplitude sin(Frequency t)) with the axial speed Axial Speed (1 + Amplitude cos(Frequency t)), the strain Strain Rate (1 + Amplitude sin(Frequency t)) (x, -y, 0), Shadden's double gyre with a second gyre in x-z on [0, 2] x [0, 1] x [0, 1], the ABC flow with A = sqrt(3) (1 + Amplitude sin(Frequency t)).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3" default_values="32 32 32">
        <IntRangeDomain name="range" min="2 2 2"/>
        <Documentation>Number of grid points along x, y and z.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ModelBounds" command="SetModelBounds" number_of_elements="6" default_values="0 1 0 1 0 1">
        <Documentation>The box sampled: xmin xmax ymin ymax zmin zmax.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TornadoTime" command="SetTornadoTime" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Tornado: the time argument of Crawfis' function.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Omega" command="SetOmega" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <Documentation>Rotation: angular velocity about z.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Matrix" command="SetMatrix" number_of_elements="9" default_values="0.1 0 0 0 0.1 0 0 0 0.1" panel_visibility="advanced">
        <Documentation>Linear: the matrix A of v = A x, row by row.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UniformVector" command="SetUniformVector" number_of_elements="3" default_values="1 0 0" panel_visibility="advanced">
        <Documentation>Uniform: the constant vector.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Amplitude" command="SetAmplitude" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <Documentation>Unsteady flows: the relative amplitude of the modulation in time (and the double gyre's epsilon).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Frequency" command="SetFrequency" number_of_elements="1" default_values="6.283185307179586" panel_visibility="advanced">
        <Documentation>Unsteady flows: the angular frequency of the modulation (period 2 pi / Frequency; the default gives period 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxialSpeed" command="SetAxialSpeed" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <Documentation>Unsteady Rotation: the mean speed along z.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StrainRate" command="SetStrainRate" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <Documentation>Unsteady Strain: the mean strain rate.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GyreAmplitude" command="SetGyreAmplitude" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <Documentation>Double Gyre 3D: the amplitude of the x-y gyre's stream function (the x-z gyre has half of it; 0.1 is Shadden's).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeInterval" command="SetTimeInterval" number_of_elements="2" default_values="0 1">
        <Documentation>Unsteady flows: the first and last time step advertised (steady flows advertise none).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" values="6 7 8 9"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps" number_of_elements="1" default_values="21">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Unsteady flows: how many time steps are advertised, evenly spread over Time Interval. Any time in between can be asked for too: the flow is sampled at exactly the time requested.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowType" values="6 7 8 9"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time steps advertised (none for a steady flow).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Flow Volumes"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
