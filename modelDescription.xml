<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ArmouredVehicle" guid="{7b9cc998-13da-4fc3-ba47-68086d6a9fad}" description="17-DOF wheeled armoured vehicle with a gun turret: lateral response to firing impact (Aparow et al.)" version="0.1.0" author="The armoured_vehicle developers" license="MIT" generationTool="armoured_vehicle 0.1.0 (src/fmi/model_description.rs)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ArmouredVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m/(m/s)">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Dimensionless">
      <Real quantity="Dimensionless" unit="1"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="TranslationalStiffness">
      <Real quantity="TranslationalStiffness" unit="N/m"/>
    </SimpleType>
    <SimpleType name="TranslationalDamping">
      <Real quantity="TranslationalDampingConstant" unit="N.s/m"/>
    </SimpleType>
    <SimpleType name="Inertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Frequency">
      <Real quantity="Frequency" unit="1/s"/>
    </SimpleType>
    <SimpleType name="Area">
      <Real quantity="Area" unit="m2"/>
    </SimpleType>
    <SimpleType name="Volume">
      <Real quantity="Volume" unit="m3"/>
    </SimpleType>
    <SimpleType name="VolumeFlowRate">
      <Real quantity="VolumeFlowRate" unit="m3/s"/>
    </SimpleType>
    <SimpleType name="Density">
      <Real quantity="Density" unit="kg/m3"/>
    </SimpleType>
    <SimpleType name="Pressure">
      <Real quantity="Pressure" unit="Pa"/>
    </SimpleType>
    <SimpleType name="Power">
      <Real quantity="Power" unit="W"/>
    </SimpleType>
    <SimpleType name="RotationalStiffness">
      <Real quantity="RotationalSpringConstant" unit="N.m/rad"/>
    </SimpleType>
    <SimpleType name="RotationalDamping">
      <Real quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    </SimpleType>
    <SimpleType name="TorquePerLength">
      <Real quantity="TorquePerLength" unit="N.m/m"/>
    </SimpleType>
    <SimpleType name="TorquePerVelocity">
      <Real quantity="TorquePerVelocity" unit="N.m/(m/s)"/>
    </SimpleType>
    <SimpleType name="Ammunition">
      <Enumeration>
        <Item name="S60_57mm" value="1" description="57 mm S-60 (Table 2)"/>
        <Item name="KwK42_75mm" value="2" description="75 mm KwK 42 (Table 2)"/>
        <Item name="Custom" value="3" description="The custom_* parameters"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: the computation continues"/>
    <Category name="logStatusDiscard" description="A step was discarded (fmi2Discard), e.g. a tip-over; always reported"/>
    <Category name="logStatusError" description="Errors (fmi2Error); always reported to the logger"/>
    <Category name="logStatusFatal" description="Fatal errors (fmi2Fatal), e.g. a caught panic; always reported"/>
    <Category name="logCalls" description="Trace of the fmi2 calls and their arguments"/>
    <Category name="logInfo" description="Information: what the FMU does by itself, e.g. its scheduled shot"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="steering_wheel_angle" valueReference="1" description="Steering-wheel angle theta_sw (positive turns left, ISO 8855)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-12.566370614359172" max="12.566370614359172" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="fire_trigger" valueReference="2" description="Fire trigger: a shot on the rising edge, a burst (one shot per functional cycle) while held" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="turret_bearing" valueReference="3" description="Commanded turret bearing relative to the hull's x axis (positive to the left); the turret starts laid on its initial value" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-12.566370614359172" max="12.566370614359172" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="steering_wheel_torque" valueReference="9" description="Driver's hand torque on the free steering wheel in hands-off mode (parameter steering.hands_off = 1; positive turns left)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-200" max="200" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="afs_road_wheel_angle" valueReference="4" description="Additional front road-wheel angle from an active front steering actuator, added at the linkage" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-0.2617993877991494" max="0.2617993877991494" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="brake_torque_fl" valueReference="5" description="Brake torque on the front-left wheel" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="0" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="brake_torque_fr" valueReference="6" description="Brake torque on the front-right wheel" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="0" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="brake_torque_rl" valueReference="7" description="Brake torque on the rear-left wheel" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="0" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="brake_torque_rr" valueReference="8" description="Brake torque on the rear-right wheel" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="0" max="20000" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="road_bank_angle" valueReference="10" description="Road bank angle under the vehicle (positive = the road's left side higher); tilts gravity in the road's axes exactly" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-0.6108652381980153" max="0.6108652381980153" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="road_grade_angle" valueReference="11" description="Road grade angle under the vehicle (positive = uphill ahead); tilts gravity in the road's axes exactly" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-0.6108652381980153" max="0.6108652381980153" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="road_height_fl" valueReference="12" description="Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the front-left wheel" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="road_height_fr" valueReference="13" description="Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the front-right wheel" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="road_height_rl" valueReference="14" description="Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the rear-left wheel" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="road_height_rr" valueReference="15" description="Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the rear-right wheel" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="road_height_rate_fl" valueReference="16" description="Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the front-left wheel" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="road_height_rate_fr" valueReference="17" description="Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the front-right wheel" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="road_height_rate_rl" valueReference="18" description="Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the rear-left wheel" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="road_height_rate_rr" valueReference="19" description="Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the rear-right wheel" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="road_friction_scale_fl" valueReference="20" description="Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the front-left wheel" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="road_friction_scale_fr" valueReference="21" description="Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the front-right wheel" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="road_friction_scale_rl" valueReference="22" description="Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the rear-left wheel" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="road_friction_scale_rr" valueReference="23" description="Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the rear-right wheel" causality="input" variability="continuous">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="yaw_rate" valueReference="100" description="Yaw rate r of the hull" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="lateral_displacement" valueReference="101" description="Earth-frame lateral position Y of the centre of gravity (departure from the initial path)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="yaw_angle" valueReference="102" description="Yaw (heading) angle psi of the hull" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="sideslip_angle" valueReference="103" description="Vehicle sideslip angle beta = atan2(v_y, v_x) at the centre of gravity" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="lateral_acceleration" valueReference="104" description="Lateral acceleration a_y of the centre of gravity, body y axis" causality="output" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="longitudinal_speed" valueReference="105" description="Longitudinal speed v_x, body x axis" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="longitudinal_position" valueReference="106" description="Earth-frame longitudinal position X of the centre of gravity" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="roll_angle" valueReference="107" description="Roll angle of the sprung body" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pitch_angle" valueReference="108" description="Pitch angle of the sprung body (positive nose down, ISO)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="road_wheel_angle" valueReference="109" description="Front road-wheel steer angle delta_f (steering linkage plus active front steering)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="turret_angle" valueReference="110" description="Actual turret angle relative to the hull's x axis" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="recoil_force" valueReference="111" description="Recoil force on the hull, mean over the last internal step" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="normal_load_fl" valueReference="112" description="Tyre normal load, front left" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="normal_load_fr" valueReference="113" description="Tyre normal load, front right" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="normal_load_rl" valueReference="114" description="Tyre normal load, rear left" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="normal_load_rr" valueReference="115" description="Tyre normal load, rear right" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheel_lift_off" valueReference="116" description="True while any tyre's normal load is zero (a wheel has left the ground)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="lateral_speed" valueReference="117" description="Lateral speed v_y, body y axis" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="longitudinal_acceleration" valueReference="118" description="Longitudinal acceleration a_x of the centre of gravity, body x axis" causality="output" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="shots_fired" valueReference="119" description="Number of shots fired since the start" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="drive_torque" valueReference="120" description="Total drive torque on the front axle (held throttle, plus the optional governor)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="heave" valueReference="121" description="Heave of the sprung body from its static equilibrium (positive up)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheel_speed_fl" valueReference="122" description="Wheel spin speed, front left" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wheel_speed_fr" valueReference="123" description="Wheel spin speed, front right" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wheel_speed_rl" valueReference="124" description="Wheel spin speed, rear left" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="wheel_speed_rr" valueReference="125" description="Wheel spin speed, rear right" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="slip_angle_fl" valueReference="126" description="Tyre slip angle alpha (eq. 22), front left: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="slip_angle_fr" valueReference="127" description="Tyre slip angle alpha (eq. 22), front right: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="slip_angle_rl" valueReference="128" description="Tyre slip angle alpha (eq. 22), rear left: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="slip_angle_rr" valueReference="129" description="Tyre slip angle alpha (eq. 22), rear right: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="slip_ratio_fl" valueReference="130" description="Longitudinal slip ratio kappa (eq. 23), front left: positive when driving" causality="output" variability="continuous">
      <Real declaredType="Dimensionless" unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="slip_ratio_fr" valueReference="131" description="Longitudinal slip ratio kappa (eq. 23), front right: positive when driving" causality="output" variability="continuous">
      <Real declaredType="Dimensionless" unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="slip_ratio_rl" valueReference="132" description="Longitudinal slip ratio kappa (eq. 23), rear left: positive when driving" causality="output" variability="continuous">
      <Real declaredType="Dimensionless" unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="slip_ratio_rr" valueReference="133" description="Longitudinal slip ratio kappa (eq. 23), rear right: positive when driving" causality="output" variability="continuous">
      <Real declaredType="Dimensionless" unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="steering_wheel_angle_actual" valueReference="134" description="Steering-wheel angle: the held input, or the free wheel's angle in hands-off mode" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="steering_wheel_reaction_torque" valueReference="135" description="Reaction torque of the steering system on the steering wheel, K_sc (theta_sc - theta_sw), positive turning it left: the driver's feel, for force feedback" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="peak_abs_yaw_rate" valueReference="136" description="Largest |yaw rate| since the start, over every internal step" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="peak_abs_yaw_angle" valueReference="137" description="Largest |yaw angle| since the start, over every internal step" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="peak_abs_roll_angle" valueReference="138" description="Largest |roll angle| since the start, over every internal step" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="min_normal_load" valueReference="139" description="Smallest normal load of the four tyres since the start, over every internal step" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="first_lift_off_time" valueReference="140" description="End of the first internal step with a wheel off the ground; -1 before any" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="lift_off_duration" valueReference="141" description="Total time with any wheel off the ground since the start (internal steps ending lifted)" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="tipped_over" valueReference="180" description="True once a step has taken the whole centre of gravity over the line of the outer contact points, moving out (in roll or pitch): the vehicle turns over and the simulation has ended (the step was discarded)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="tip_over_time" valueReference="181" description="Time at which the vehicle tipped over (the end of the step whose centre of gravity crossed the outer contact line); -1 while it has not" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheel_lift_fl" valueReference="142" description="Height above the road of the contact point of the tyre, front left (0 on the ground)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheel_lift_fr" valueReference="143" description="Height above the road of the contact point of the tyre, front right (0 on the ground)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheel_lift_rl" valueReference="144" description="Height above the road of the contact point of the tyre, rear left (0 on the ground)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheel_lift_rr" valueReference="145" description="Height above the road of the contact point of the tyre, rear right (0 on the ground)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="two_wheel_lift" valueReference="146" description="True while both wheels of one side are at least 50.8 mm off the road (NHTSA's two-wheel lift)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="stability_margin" valueReference="147" description="Stability margin: the smallest gravity lever of the whole vehicle about the lines of its left, right, front and rear contact points (the vehicle tips over where it crosses zero moving out)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="gun_azimuth" valueReference="160" description="Earth-frame azimuth of the gun barrel from the X axis (the hull's initial heading), positive to the left; continuous (yaw + turret angle on a level hull, not wrapped)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="gun_elevation" valueReference="161" description="Earth-frame elevation of the gun barrel above the horizontal, positive up (the barrel is level in the hull: the hull's roll and pitch tilt it)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="gun_azimuth_rate" valueReference="162" description="Rate of the barrel's earth-frame azimuth, from the hull's yaw, roll and pitch rates and the turret rate" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="gun_elevation_rate" valueReference="163" description="Rate of the barrel's earth-frame elevation, from the hull's yaw, roll and pitch rates and the turret rate" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="aim_error_azimuth" valueReference="164" description="Aim error in azimuth: barrel azimuth less that of the commanded line of fire (the commanded turret bearing laid from the hull's initial heading), wrapped to (-pi, pi], positive to the left" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="aim_error_elevation" valueReference="165" description="Aim error in elevation: barrel elevation less that of the commanded line of fire (level), positive up" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="muzzle_x" valueReference="166" description="Earth-frame position X of the muzzle" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="muzzle_y" valueReference="167" description="Earth-frame position Y of the muzzle" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="muzzle_z" valueReference="168" description="Height of the muzzle above the road plane (earth Z, up)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="initial_speed" valueReference="200" description="Initial forward speed; the throttle is held at its cruise torque, the set speed of the optional governor (paper: 40 or 60 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h" min="0" max="40" start="11.11111111111111"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="ammunition" valueReference="201" description="Ammunition: 1 = 57 mm S-60, 2 = 75 mm KwK 42 (Table 2), 3 = custom (the custom_* parameters)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Ammunition" start="2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="ammunition_number" valueReference="300" description="The round as an Integer, for importers that ignore Enumeration parameters (libcosim, ecos): 0 = as ammunition says, 1 = 57 mm S-60, 2 = 75 mm KwK 42, 3 = custom; other than 0 it overrides ammunition" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="custom_projectile_mass" valueReference="202" description="Projectile mass m_m of the custom round (used when ammunition = 3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="0.001" max="1000" start="6.8"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="custom_charge_mass" valueReference="203" description="Propellant charge mass m_w of the custom round (used when ammunition = 3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="0" max="1000" start="2.41"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="custom_muzzle_velocity" valueReference="204" description="Muzzle velocity v_0 of the custom round (used when ammunition = 3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Velocity" unit="m/s" min="1" max="3000" start="925"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="custom_cycle_time" valueReference="205" description="Functional cycle time t_FC of the custom round: recoil pulse length and burst interval (used when ammunition = 3)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0.001" max="10" start="0.25"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="road_friction" valueReference="206" description="Road friction scale factor mu on the tyres' peak forces (1 = the dry asphalt of the tyre data)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="sprung_mass" valueReference="207" description="Sprung (body) mass m_b (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="100" max="20000" start="4210"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheel_mass" valueReference="208" description="Mass of each wheel (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="10" max="1000" start="50"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="yaw_inertia" valueReference="209" description="Yaw inertia I_z of the vehicle, turret included (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="2000" max="1000000" start="4700"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="roll_inertia" valueReference="210" description="Roll inertia of the sprung body (Table 1, 'Roll Inertia')" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="500" max="1000000" start="4300"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="pitch_inertia" valueReference="211" description="Pitch inertia of the sprung body (Table 1, 'Pitch Inertia')" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="1000" max="1000000" start="5000"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wheel_inertia" valueReference="212" description="Spin inertia of each wheel (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="0.1" max="1000" start="15"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="tyre_radius" valueReference="213" description="Tyre rolling radius R_w (Table 1, printed 0.47 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.1" max="2" start="0.47"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="cg_to_front_axle" valueReference="214" description="Distance l_f from the centre of gravity to the front axle (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.1" max="10" start="1.07"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="cg_to_rear_axle" valueReference="215" description="Distance l_r from the centre of gravity to the rear axle (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.1" max="10" start="2.23"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="track_width" valueReference="216" description="Track width t (Table 1, 'vehicle width')" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.8" max="5" start="1.9"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="tyre_stiffness" valueReference="217" description="Vertical tyre stiffness K_t (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" min="15000" max="100000000" start="100000"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="suspension_stiffness" valueReference="218" description="Suspension spring stiffness K_s (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" min="100" max="100000000" start="25000"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="suspension_damping" valueReference="219" description="Suspension damping C_s (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" min="10" max="100000" start="8000"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="trunnion_offset" valueReference="220" description="Distance c_fire of the trunnion behind the centre of gravity (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="-5" max="5" start="0.35"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="cg_height" valueReference="221" description="Height of the sprung mass's centre of gravity above the ground (not in the paper: a light 4x4 armoured hull, see the model documentation)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.5" max="3.5" start="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="trunnion_height" valueReference="222" description="Height of the gun trunnion above the ground (not in the paper, see the model documentation)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="6" start="1.9"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="internal_step" valueReference="223" description="Fixed internal integration step (paper: 1 ms)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0.000001" max="0.001" start="0.001"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="ride.roll_centre_height_front" valueReference="224" description="Height of the front roll centre (not in the paper: a beam axle's lateral link near hub height)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="0.9" start="0.45"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="ride.roll_centre_height_rear" valueReference="225" description="Height of the rear roll centre (not in the paper: a beam axle's lateral link near hub height)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="0.9" start="0.45"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="ride.anti_roll_front" valueReference="226" description="Anti-roll bar stiffness of the front axle (not in the paper: 4.1 deg/g suspension roll, 70 % of the load transfer at the front)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0" max="100000000" start="250000"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="ride.anti_roll_rear" valueReference="227" description="Anti-roll bar stiffness of the rear axle (not in the paper: none, see the model documentation)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0" max="100000000" start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="handling.drag_coefficient" valueReference="228" description="Aerodynamic drag coefficient C_d (eq. 15)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0" max="5" start="0.29"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="handling.frontal_area" valueReference="229" description="Frontal area A (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Area" unit="m2" min="0" max="50" start="5"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="handling.air_density" valueReference="230" description="Air density rho (ISA sea level)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Density" unit="kg/m3" min="0" max="5" start="1.225"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="handling.rolling_resistance_coefficient" valueReference="231" description="Rolling-resistance coefficient C_r (eq. 15)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0" max="0.5" start="0.01"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="handling.wheel_viscous_friction" valueReference="232" description="Viscous friction of each wheel bearing (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tyre.rated_load" valueReference="233" description="Rated load of the vehicle's tyre: the load-scaling reference (not in the paper: the front wheels' static load)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="100" max="1000000" start="14500"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tyre.cornering_stiffness_scale" valueReference="234" description="Scale on the cornering stiffness (lambda_Ky: 0.15 per degree at the rated load, Gillespie's radial tyre)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="20" start="0.476"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="tyre.trail_scale" valueReference="235" description="Scale on the pneumatic trail (tyre size: 0.47 m against the passenger-car tyre's 0.31 m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="20" start="1.5"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="tyre.lateral_friction_scale" valueReference="320" description="Peak lateral friction scale of the tyre (lambda_muy; 1 = the 1987 set's, the paper vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="tyre.longitudinal_friction_scale" valueReference="321" description="Peak longitudinal friction scale of the tyre (lambda_mux; 1 = the 1987 set's, the paper vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="tyre.longitudinal_stiffness_scale" valueReference="322" description="Scale on the longitudinal slip stiffness (lambda_Kx; 1 = the 1987 set's, the paper vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.05" max="20" start="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="tyre.lateral_relaxation_length" valueReference="323" description="Lateral tyre relaxation length at the rated load, load-dependent as the cornering stiffness (0 = none, the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="tyre.longitudinal_relaxation_length" valueReference="324" description="Longitudinal tyre relaxation length at the rated load, load-dependent as the slip stiffness (0 = none, the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="kingpin.caster_angle" valueReference="236" description="Caster angle of the front steering axes (not in the paper: 4 deg, a beam front axle)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0.06981317007977318"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="kingpin.inclination" valueReference="237" description="Kingpin inclination of the front steering axes (not in the paper: 8 deg, a beam front axle)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0.13962634015954636"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="kingpin.offset" valueReference="238" description="Kingpin offset at the ground, scrub radius (not in the paper: 0.05 m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="-0.3" max="0.3" start="0.05"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="gun.turret_inertia" valueReference="239" description="Turret yaw inertia about its own axis (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="1" max="4000" start="1200"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="gun.turret_max_rate" valueReference="240" description="Turret traverse rate limit (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="0.001" max="10" start="0.6981317007977318"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="gun.turret_max_torque" valueReference="241" description="Turret traverse drive torque limit (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" unit="N.m" min="1" max="1000000" start="6000"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="gun.turret_position_gain" valueReference="242" description="Position-loop gain of the traverse servo" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" unit="1/s" min="0.001" max="1000" start="5"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="gun.turret_rate_gain" valueReference="243" description="Rate-loop gain of the traverse servo" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Frequency" unit="1/s" min="0.001" max="10000" start="40"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="gun.barrel_length" valueReference="340" description="Distance from the trunnion to the muzzle along the barrel (not in the paper: the 75 mm KwK 42's L/70 barrel, 70 x 75 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0" max="12" start="5.25"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="powertrain.max_drive_torque" valueReference="244" description="Maximum total drive torque at the front wheels (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" unit="N.m" min="0" max="1000000" start="8000"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="powertrain.max_power" valueReference="245" description="Maximum power at the wheels (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Power" unit="W" min="1" max="100000000" start="150000"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="powertrain.speed_gain" valueReference="246" description="Proportional gain of the optional speed governor (0: throttle held, the paper's 'no driver input')" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TorquePerVelocity" unit="N.m/(m/s)" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="powertrain.speed_integral_gain" valueReference="247" description="Integral gain of the optional speed governor (0: throttle held)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TorquePerLength" unit="N.m/m" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="steering.steering_wheel_inertia" valueReference="248" description="Steering-wheel moment of inertia, kg m^2 (T3, first I_sc). In the dynamics in hands-off mode (steering.hands_off = 1); with the wheel angle held it is the driver's." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0001" max="10" start="0.035"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="steering.steering_wheel_damping" valueReference="249" description="Steering-wheel viscous damping, N m s/rad (T3, first B_sc). In the dynamics in hands-off mode." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0" max="100" start="0.36"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="steering.column_inertia" valueReference="250" description="Steering-column moment of inertia I_sc, kg m^2 (T3, second I_sc)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0001" max="10" start="0.055"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="steering.column_damping" valueReference="251" description="Steering-column viscous damping B_sc, N m s/rad (T3, second B_sc)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0" max="100" start="0.26"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="steering.column_stiffness" valueReference="252" description="Steering-column rotational stiffness K_sc between wheel and column, N m/rad (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="10" max="10000000" start="42000"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="steering.torsion_bar_stiffness" valueReference="253" description="Torsion-bar rotational stiffness K_tr of the rotary valve, N m/rad (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="10" max="10000000" start="35000"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="steering.pump_flow" valueReference="254" description="Pump flow rate Q_s, m^3/s (T3). Zero disables the assist." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="VolumeFlowRate" unit="m3/s" min="0" max="0.01" start="0.0002"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="steering.piston_area" valueReference="255" description="Piston area A_p, m^2 (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Area" unit="m2" min="0.00001" max="0.1" start="0.005"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="steering.cylinder_length" valueReference="256" description="Cylinder length L, m (T3); each chamber is A_p (L/2 +- kappa y_L) long." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.125" max="2" start="0.15"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="steering.fluid_density" valueReference="257" description="Fluid density rho, kg/m^3 (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Density" unit="kg/m3" min="100" max="2000" start="825"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="steering.supply_volume" valueReference="258" description="Fluid volume on the supply side V_s, m^3 (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Volume" unit="m3" min="0.0000001" max="0.01" start="0.000082"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="steering.bulk_modulus" valueReference="259" description="Effective fluid bulk modulus beta_f, Pa (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Pressure" unit="Pa" min="10000000" max="10000000000" start="750000000"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="steering.linkage_friction" valueReference="260" description="Coulomb friction of the steering linkage C_SL, N (T3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" min="0" max="10000" start="0.5"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="steering.linkage_stiffness" valueReference="261" description="Steering-linkage rotational stiffness K_SL between the linkage and each road wheel, N m/rad (T3). Eq. 34-35 are written per wheel (I_fi,j), so the one road-wheel coordinate of both wheels sees 2 K_SL." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="10" max="100000000" start="15500"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="steering.valve_nominal_area" valueReference="262" description="Metering-orifice area of the centred valve A_1 = A_2 = A_0, m^2 (T3: 2.5 mm^2)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Area" unit="m2" min="0.00000003" max="0.001" start="0.0000025"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="steering.sector_gear_ratio" valueReference="263" description="Sector-gear ratio eta_sg (-), torque ratio of the sector stage (CP: 0.5)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="steering.forward_efficiency" valueReference="264" description="Forward (gear drives linkage) efficiency eta_f (-) (CP: 0.985)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.3" max="1" start="0.985"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="steering.backward_efficiency" valueReference="265" description="Backward (linkage drives gear) efficiency eta_B (-) (CP: 0.985)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.3" max="1" start="0.985"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="steering.universal_joint_angle" valueReference="266" description="Universal-joint angle phi, rad (CP: 20 deg)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0" max="1" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="steering.steering_arm" valueReference="267" description="Steering arm l = linkage ratio N_M, m/rad: linkage travel per road-wheel radian (CP: steering arm 0.2 m)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.01" max="0.24" start="0.2"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="steering.discharge_coefficient" valueReference="268" description="Orifice discharge coefficient C_do (-) (CP: 0.6)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.01" max="1" start="0.6"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="steering.worm_gear_ratio" valueReference="269" description="Worm-stage ratio N_w (-) (choice: 47). The total gear torque ratio is G = N_w eta_sg = 23.5; with R_PA = N_M the overall ratio is 22.1:1." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="1" max="500" start="47"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="steering.pitman_arm_radius" valueReference="270" description="Pitman-arm radius R_PA, m (choice: 0.2 m; +-35 deg arm swing at lock)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.01" max="2" start="0.2"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="steering.cylinder_lever_ratio" valueReference="271" description="Cylinder lever ratio kappa (-): piston travel per linkage travel, the cylinder acting on the Pitman arm at kappa R_PA = 0.1 m (choice: 0.5, so that the lock travel fits the 0.15 m cylinder)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Dimensionless" unit="1" min="0.01" max="0.6" start="0.5"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="steering.linkage_mass" valueReference="272" description="Steering-linkage mass M_L (drag link, Pitman arm, piston), kg (choice: 20)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="0.1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="steering.linkage_damping" valueReference="273" description="Steering-linkage viscous damping B_L (cylinder seals, joints), N s/m (choice: 1e4; the linearised model is stable for about 5e3..1.5e4)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" min="0" max="10000000" start="10000"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="steering.column_friction" valueReference="274" description="Coulomb friction of the column / universal joint F_C, N m (choice: 0.3)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" unit="N.m" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="steering.road_wheel_inertia" valueReference="275" description="Steer inertia of both front road wheels about their kingpins, kg m^2 (choice: 10, two 50 kg wheels of 0.47 m radius with hubs)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Inertia" unit="kg.m2" min="0.01" max="1000" start="10"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="steering.road_wheel_damping" valueReference="276" description="Steer damping of both road wheels B_fw (bushings), N m s/rad (choice: 250)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0" max="1000000" start="250"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="steering.road_wheel_friction" valueReference="277" description="Kingpin Coulomb friction of both road wheels C_fw, N m (choice: 40)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Torque" unit="N.m" min="0" max="10000" start="40"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="steering.relief_pressure" valueReference="278" description="Pump relief-valve cracking pressure above P_o, Pa (choice: 100 bar)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Pressure" unit="Pa" min="100000" max="100000000" start="10000000"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="steering.lock_angle" valueReference="279" description="Road-wheel full lock delta_lock, rad (choice: 35 deg). The gear stop is at y_L = N_M delta_lock." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0.001" max="0.74" start="0.6108652381980153"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="steering.hands_off" valueReference="280" description="Steering input mode: 0 = the driver holds the steering-wheel angle (input steering_wheel_angle), 1 = hands-off: the steering wheel is free and the driver's hand torque (input steering_wheel_torque) acts on it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="steering.max_substep" valueReference="281" description="Largest internal integration step of the steering in the split integrator (an option of the native model only; the default coupled integrator takes one ROS2 step per vehicle step, stage by stage with the vehicle, and uses this only in its fallback), s (choice: 2.5e-4, i.e. four ROS2 steps per 1 ms vehicle step, for the 1 % step-response convergence with the two wheels' K_SL in parallel; 5e-4 halves the steering's cost and moves the paper's cases by at most 1e-2 of each signal's peak, 1e-3 by at most 5e-2, most in the slip ratio of a wheel landing after lift-off)." causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0.000001" max="0.002" start="0.00025"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="limits.bump_travel" valueReference="282" description="Wheel travel from the static position to the bump stop (not in the paper: half the free stroke of a HMMWV-class shock, see the model documentation)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.01" max="1" start="0.096"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="limits.rebound_travel" valueReference="283" description="Wheel travel from the static position to the rebound stop (not in the paper: half the free stroke of a HMMWV-class shock)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.01" max="1" start="0.096"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="limits.stop_stiffness" valueReference="284" description="Stiffness of the bump and rebound stops at the wheel (not in the paper: secant of the ADAMS/Car elastomer stop at the wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" min="1000" max="1000000000" start="500000"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="limits.tyre_damping" valueReference="285" description="Vertical damping of each tyre (not in the paper: a 37x12.5R16.5 tyre)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" min="0" max="100000" start="3480"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="limits.tyre_section_height" valueReference="286" description="Tyre section height, the deflection at which the rim reaches the road (not in the paper: 37x12.5R16.5, 0.470 m free radius on a 0.210 m rim)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" min="0.02" max="1" start="0.26"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="limits.rim_stiffness" valueReference="287" description="Stiffness of the rim on the road once the tyre is deflected by its section height (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" min="10000" max="1000000000" start="2000000"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="scheduled_shot_enabled" valueReference="400" description="The FMU fires one shot by itself at scheduled_shot_time (the paper's firing case for a tool that only presses simulate), unless this is false or the importer sets fire_trigger at any time: then the trigger is the importer's alone" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="scheduled_shot_time" valueReference="401" description="Simulation time of the FMU's own shot (scheduled_shot_enabled); paper: 1.5 s" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="0" max="1000000" start="1.5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies="6 91 92 93 99 100 118 119 121 122 123 124 125"/>
      <Unknown index="30" dependencies="84"/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 95 96 97 98 99 100 101 102 103 106 109 110 111 112 113 114 115 116 117 118 122 123 125"/>
      <Unknown index="34" dependencies="6"/>
      <Unknown index="35" dependencies="4"/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 92 93 95 96 98 99 100 101 102 103 106 111 113 114 115 116 118 123 125"/>
      <Unknown index="38" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 92 93 95 96 98 99 100 101 102 103 106 111 113 114 115 116 118 123 125"/>
      <Unknown index="39" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 91 92 93 95 96 98 99 100 101 102 103 106 111 112 113 114 115 116 118 122 123 125"/>
      <Unknown index="40" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 91 92 93 95 96 98 99 100 101 102 103 106 111 112 113 114 115 116 118 122 123 125"/>
      <Unknown index="41" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 92 93 95 96 98 99 100 101 102 103 106 111 113 114 115 116 118 123 125"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 96 98 99 100 101 102 103 106 111 113 114 115 116 117 118 119 121 122 123 124 125"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 98 99 100 102 103 106 113 114 115 116 117 118 122 123 125"/>
      <Unknown index="46" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 95 96 97 98 99 100 101 102 103 106 109 110 111 112 113 114 115 116 117 118 122 123 125"/>
      <Unknown index="47" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 98 99 100 102 103 106 113 114 115 116 117 118 122 123"/>
      <Unknown index="48" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 98 99 100 102 103 106 113 114 115 116 117 118 122 123"/>
      <Unknown index="49" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 84 91 92 93 98 99 100 102 103 106 113 114 115 117 118 122 123"/>
      <Unknown index="50" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 84 91 92 93 98 99 100 102 103 106 113 114 115 117 118 122 123"/>
      <Unknown index="51" dependencies="6 84"/>
      <Unknown index="52" dependencies="6 84"/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 98 99 100 102 103 106 113 114 115 116 117 118 122 123"/>
      <Unknown index="56" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 98 99 100 102 103 106 113 114 115 116 117 118 122 123"/>
      <Unknown index="57" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 84 91 92 93 98 99 100 102 103 106 113 114 115 117 118 122 123"/>
      <Unknown index="58" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 84 91 92 93 98 99 100 102 103 106 113 114 115 117 118 122 123"/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="2 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 91 92 93 95 96 98 99 100 101 102 103 106 111 112 113 114 115 116 118 122 123 125"/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies="92 93 99 100 101"/>
      <Unknown index="75" dependencies="4"/>
      <Unknown index="76" dependencies="2 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 95 96 97 98 99 100 101 102 103 106 109 110 111 112 113 114 115 116 117 118 122 123 125"/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies="4"/>
      <Unknown index="80" dependencies="2 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 84 91 92 93 95 96 97 98 99 100 101 102 103 106 109 110 111 112 113 114 115 116 117 118 122 123 125"/>
      <Unknown index="81" dependencies="2 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 92 93 96 98 99 100 101 102 103 105 106 107 109 110 111 113 114 115 116 118 123 125 134"/>
      <Unknown index="82" dependencies="4 134"/>
      <Unknown index="83" dependencies="2 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 84 92 99 100 102 103 105 106 107 113 114 115"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
