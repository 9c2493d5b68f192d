<mujoco model="multipih_Q3_wrist">
  <compiler angle="radian"/>

  <option ccd_tolerance="1e-09" integrator="implicitfast" cone="elliptic" ccd_iterations="50"/>

  <statistic extent="0.8" center="0.45 0.1 0.1"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <worldbody>
    <geom name="table" size="0.6 0.6 0.005" pos="0.35 0 -0.005" type="box" contype="0" conaffinity="0" rgba="0.85 0.85 0.82 1"/>
    <light name="key" castshadow="false" pos="0.4 -0.4 1.2" dir="0 0.287348 -0.957826"/>
    <body name="hole_plate" pos="0.45 0.1 0.1">
      <geom name="hole0_seg0" size="0.005 0.00201495 0.022" pos="0.010005 0 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg1" size="0.005 0.00201495 0.022" pos="0.00966409 0.00258948 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg2" size="0.005 0.00201495 0.022" pos="0.00866458 0.0050025 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg3" size="0.005 0.00201495 0.022" pos="0.0070746 0.0070746 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg4" size="0.005 0.00201495 0.022" pos="0.0050025 0.00866458 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg5" size="0.005 0.00201495 0.022" pos="0.00258948 0.00966409 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg6" size="0.005 0.00201495 0.022" pos="0 0.010005 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg7" size="0.005 0.00201495 0.022" pos="-0.00258948 0.00966409 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg8" size="0.005 0.00201495 0.022" pos="-0.0050025 0.00866458 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg9" size="0.005 0.00201495 0.022" pos="-0.0070746 0.0070746 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg10" size="0.005 0.00201495 0.022" pos="-0.00866458 0.0050025 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg11" size="0.005 0.00201495 0.022" pos="-0.00966409 0.00258948 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg12" size="0.005 0.00201495 0.022" pos="-0.010005 0 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg13" size="0.005 0.00201495 0.022" pos="-0.00966409 -0.00258948 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg14" size="0.005 0.00201495 0.022" pos="-0.00866458 -0.0050025 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg15" size="0.005 0.00201495 0.022" pos="-0.0070746 -0.0070746 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg16" size="0.005 0.00201495 0.022" pos="-0.0050025 -0.00866458 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg17" size="0.005 0.00201495 0.022" pos="-0.00258948 -0.00966409 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg18" size="0.005 0.00201495 0.022" pos="0 -0.010005 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg19" size="0.005 0.00201495 0.022" pos="0.00258948 -0.00966409 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg20" size="0.005 0.00201495 0.022" pos="0.0050025 -0.00866458 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg21" size="0.005 0.00201495 0.022" pos="0.0070746 -0.0070746 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg22" size="0.005 0.00201495 0.022" pos="0.00866458 -0.0050025 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg23" size="0.005 0.00201495 0.022" pos="0.00966409 -0.00258948 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg0" size="0.005 0.00201495 0.022" pos="0.032005 0.002 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg1" size="0.005 0.00201495 0.022" pos="0.0316641 0.00458948 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg2" size="0.005 0.00201495 0.022" pos="0.0306646 0.0070025 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg3" size="0.005 0.00201495 0.022" pos="0.0290746 0.0090746 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg4" size="0.005 0.00201495 0.022" pos="0.0270025 0.0106646 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg5" size="0.005 0.00201495 0.022" pos="0.0245895 0.0116641 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg6" size="0.005 0.00201495 0.022" pos="0.022 0.012005 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg7" size="0.005 0.00201495 0.022" pos="0.0194105 0.0116641 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg8" size="0.005 0.00201495 0.022" pos="0.0169975 0.0106646 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg9" size="0.005 0.00201495 0.022" pos="0.0149254 0.0090746 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg10" size="0.005 0.00201495 0.022" pos="0.0133354 0.0070025 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg11" size="0.005 0.00201495 0.022" pos="0.0123359 0.00458948 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg12" size="0.005 0.00201495 0.022" pos="0.011995 0.002 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg13" size="0.005 0.00201495 0.022" pos="0.0123359 -0.000589485 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg14" size="0.005 0.00201495 0.022" pos="0.0133354 -0.0030025 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg15" size="0.005 0.00201495 0.022" pos="0.0149254 -0.0050746 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg16" size="0.005 0.00201495 0.022" pos="0.0169975 -0.00666458 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg17" size="0.005 0.00201495 0.022" pos="0.0194105 -0.00766409 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg18" size="0.005 0.00201495 0.022" pos="0.022 -0.008005 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg19" size="0.005 0.00201495 0.022" pos="0.0245895 -0.00766409 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg20" size="0.005 0.00201495 0.022" pos="0.0270025 -0.00666458 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg21" size="0.005 0.00201495 0.022" pos="0.0290746 -0.0050746 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg22" size="0.005 0.00201495 0.022" pos="0.0306646 -0.0030025 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg23" size="0.005 0.00201495 0.022" pos="0.0316641 -0.000589485 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg0" size="0.005 0.00201495 0.022" pos="0.019005 0.021 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg1" size="0.005 0.00201495 0.022" pos="0.0186641 0.0235895 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg2" size="0.005 0.00201495 0.022" pos="0.0176646 0.0260025 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg3" size="0.005 0.00201495 0.022" pos="0.0160746 0.0280746 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg4" size="0.005 0.00201495 0.022" pos="0.0140025 0.0296646 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg5" size="0.005 0.00201495 0.022" pos="0.0115895 0.0306641 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg6" size="0.005 0.00201495 0.022" pos="0.009 0.031005 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg7" size="0.005 0.00201495 0.022" pos="0.00641052 0.0306641 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg8" size="0.005 0.00201495 0.022" pos="0.0039975 0.0296646 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg9" size="0.005 0.00201495 0.022" pos="0.0019254 0.0280746 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg10" size="0.005 0.00201495 0.022" pos="0.000335416 0.0260025 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg11" size="0.005 0.00201495 0.022" pos="-0.000664088 0.0235895 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg12" size="0.005 0.00201495 0.022" pos="-0.001005 0.021 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg13" size="0.005 0.00201495 0.022" pos="-0.000664088 0.0184105 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg14" size="0.005 0.00201495 0.022" pos="0.000335416 0.0159975 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg15" size="0.005 0.00201495 0.022" pos="0.0019254 0.0139254 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg16" size="0.005 0.00201495 0.022" pos="0.0039975 0.0123354 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg17" size="0.005 0.00201495 0.022" pos="0.00641052 0.0113359 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg18" size="0.005 0.00201495 0.022" pos="0.009 0.010995 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg19" size="0.005 0.00201495 0.022" pos="0.0115895 0.0113359 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg20" size="0.005 0.00201495 0.022" pos="0.0140025 0.0123354 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg21" size="0.005 0.00201495 0.022" pos="0.0160746 0.0139254 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg22" size="0.005 0.00201495 0.022" pos="0.0176646 0.0159975 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg23" size="0.005 0.00201495 0.022" pos="0.0186641 0.0184105 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg0" size="0.005 0.00201495 0.022" pos="-0.002995 0.02 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg1" size="0.005 0.00201495 0.022" pos="-0.00333591 0.0225895 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg2" size="0.005 0.00201495 0.022" pos="-0.00433542 0.0250025 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg3" size="0.005 0.00201495 0.022" pos="-0.0059254 0.0270746 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg4" size="0.005 0.00201495 0.022" pos="-0.0079975 0.0286646 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg5" size="0.005 0.00201495 0.022" pos="-0.0104105 0.0296641 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg6" size="0.005 0.00201495 0.022" pos="-0.013 0.030005 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg7" size="0.005 0.00201495 0.022" pos="-0.0155895 0.0296641 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg8" size="0.005 0.00201495 0.022" pos="-0.0180025 0.0286646 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg9" size="0.005 0.00201495 0.022" pos="-0.0200746 0.0270746 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg10" size="0.005 0.00201495 0.022" pos="-0.0216646 0.0250025 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg11" size="0.005 0.00201495 0.022" pos="-0.0226641 0.0225895 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg12" size="0.005 0.00201495 0.022" pos="-0.023005 0.02 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg13" size="0.005 0.00201495 0.022" pos="-0.0226641 0.0174105 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg14" size="0.005 0.00201495 0.022" pos="-0.0216646 0.0149975 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg15" size="0.005 0.00201495 0.022" pos="-0.0200746 0.0129254 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg16" size="0.005 0.00201495 0.022" pos="-0.0180025 0.0113354 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg17" size="0.005 0.00201495 0.022" pos="-0.0155895 0.0103359 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg18" size="0.005 0.00201495 0.022" pos="-0.013 0.009995 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg19" size="0.005 0.00201495 0.022" pos="-0.0104105 0.0103359 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg20" size="0.005 0.00201495 0.022" pos="-0.0079975 0.0113354 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg21" size="0.005 0.00201495 0.022" pos="-0.0059254 0.0129254 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg22" size="0.005 0.00201495 0.022" pos="-0.00433542 0.0149975 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg23" size="0.005 0.00201495 0.022" pos="-0.00333591 0.0174105 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg0" size="0.005 0.00201495 0.022" pos="-0.012995 -0.004 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg1" size="0.005 0.00201495 0.022" pos="-0.0133359 -0.00141052 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg2" size="0.005 0.00201495 0.022" pos="-0.0143354 0.0010025 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg3" size="0.005 0.00201495 0.022" pos="-0.0159254 0.0030746 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg4" size="0.005 0.00201495 0.022" pos="-0.0179975 0.00466458 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg5" size="0.005 0.00201495 0.022" pos="-0.0204105 0.00566409 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg6" size="0.005 0.00201495 0.022" pos="-0.023 0.006005 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg7" size="0.005 0.00201495 0.022" pos="-0.0255895 0.00566409 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg8" size="0.005 0.00201495 0.022" pos="-0.0280025 0.00466458 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg9" size="0.005 0.00201495 0.022" pos="-0.0300746 0.0030746 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg10" size="0.005 0.00201495 0.022" pos="-0.0316646 0.0010025 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg11" size="0.005 0.00201495 0.022" pos="-0.0326641 -0.00141052 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg12" size="0.005 0.00201495 0.022" pos="-0.033005 -0.004 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg13" size="0.005 0.00201495 0.022" pos="-0.0326641 -0.00658948 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg14" size="0.005 0.00201495 0.022" pos="-0.0316646 -0.0090025 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg15" size="0.005 0.00201495 0.022" pos="-0.0300746 -0.0110746 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg16" size="0.005 0.00201495 0.022" pos="-0.0280025 -0.0126646 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg17" size="0.005 0.00201495 0.022" pos="-0.0255895 -0.0136641 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg18" size="0.005 0.00201495 0.022" pos="-0.023 -0.014005 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg19" size="0.005 0.00201495 0.022" pos="-0.0204105 -0.0136641 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg20" size="0.005 0.00201495 0.022" pos="-0.0179975 -0.0126646 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg21" size="0.005 0.00201495 0.022" pos="-0.0159254 -0.0110746 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg22" size="0.005 0.00201495 0.022" pos="-0.0143354 -0.0090025 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg23" size="0.005 0.00201495 0.022" pos="-0.0133359 -0.00658948 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg0" size="0.005 0.00201495 0.022" pos="0.002005 -0.022 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg1" size="0.005 0.00201495 0.022" pos="0.00166409 -0.0194105 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg2" size="0.005 0.00201495 0.022" pos="0.000664584 -0.0169975 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg3" size="0.005 0.00201495 0.022" pos="-0.000925397 -0.0149254 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg4" size="0.005 0.00201495 0.022" pos="-0.0029975 -0.0133354 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg5" size="0.005 0.00201495 0.022" pos="-0.00541052 -0.0123359 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg6" size="0.005 0.00201495 0.022" pos="-0.008 -0.011995 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg7" size="0.005 0.00201495 0.022" pos="-0.0105895 -0.0123359 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg8" size="0.005 0.00201495 0.022" pos="-0.0130025 -0.0133354 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg9" size="0.005 0.00201495 0.022" pos="-0.0150746 -0.0149254 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg10" size="0.005 0.00201495 0.022" pos="-0.0166646 -0.0169975 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg11" size="0.005 0.00201495 0.022" pos="-0.0176641 -0.0194105 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg12" size="0.005 0.00201495 0.022" pos="-0.018005 -0.022 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg13" size="0.005 0.00201495 0.022" pos="-0.0176641 -0.0245895 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg14" size="0.005 0.00201495 0.022" pos="-0.0166646 -0.0270025 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg15" size="0.005 0.00201495 0.022" pos="-0.0150746 -0.0290746 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg16" size="0.005 0.00201495 0.022" pos="-0.0130025 -0.0306646 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg17" size="0.005 0.00201495 0.022" pos="-0.0105895 -0.0316641 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg18" size="0.005 0.00201495 0.022" pos="-0.008 -0.032005 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg19" size="0.005 0.00201495 0.022" pos="-0.00541052 -0.0316641 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg20" size="0.005 0.00201495 0.022" pos="-0.0029975 -0.0306646 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg21" size="0.005 0.00201495 0.022" pos="-0.000925397 -0.0290746 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg22" size="0.005 0.00201495 0.022" pos="0.000664584 -0.0270025 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg23" size="0.005 0.00201495 0.022" pos="0.00166409 -0.0245895 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg0" size="0.005 0.00201495 0.022" pos="0.025005 -0.017 -0.022" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg1" size="0.005 0.00201495 0.022" pos="0.0246641 -0.0144105 -0.022" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg2" size="0.005 0.00201495 0.022" pos="0.0236646 -0.0119975 -0.022" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg3" size="0.005 0.00201495 0.022" pos="0.0220746 -0.0099254 -0.022" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg4" size="0.005 0.00201495 0.022" pos="0.0200025 -0.00833542 -0.022" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg5" size="0.005 0.00201495 0.022" pos="0.0175895 -0.00733591 -0.022" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg6" size="0.005 0.00201495 0.022" pos="0.015 -0.006995 -0.022" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg7" size="0.005 0.00201495 0.022" pos="0.0124105 -0.00733591 -0.022" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg8" size="0.005 0.00201495 0.022" pos="0.0099975 -0.00833542 -0.022" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg9" size="0.005 0.00201495 0.022" pos="0.0079254 -0.0099254 -0.022" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg10" size="0.005 0.00201495 0.022" pos="0.00633542 -0.0119975 -0.022" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg11" size="0.005 0.00201495 0.022" pos="0.00533591 -0.0144105 -0.022" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg12" size="0.005 0.00201495 0.022" pos="0.004995 -0.017 -0.022" quat="0 0 0 1" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg13" size="0.005 0.00201495 0.022" pos="0.00533591 -0.0195895 -0.022" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg14" size="0.005 0.00201495 0.022" pos="0.00633542 -0.0220025 -0.022" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg15" size="0.005 0.00201495 0.022" pos="0.0079254 -0.0240746 -0.022" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg16" size="0.005 0.00201495 0.022" pos="0.0099975 -0.0256646 -0.022" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg17" size="0.005 0.00201495 0.022" pos="0.0124105 -0.0266641 -0.022" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg18" size="0.005 0.00201495 0.022" pos="0.015 -0.027005 -0.022" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg19" size="0.005 0.00201495 0.022" pos="0.0175895 -0.0266641 -0.022" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg20" size="0.005 0.00201495 0.022" pos="0.0200025 -0.0256646 -0.022" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg21" size="0.005 0.00201495 0.022" pos="0.0220746 -0.0240746 -0.022" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg22" size="0.005 0.00201495 0.022" pos="0.0236646 -0.0220025 -0.022" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole6_seg23" size="0.005 0.00201495 0.022" pos="0.0246641 -0.0195895 -0.022" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole_bottom" size="0.045 0.005" pos="0 0 -0.049" type="cylinder" contype="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.5 0.52 0.56 1"/>
      <geom name="hole_top_surface" size="0.045 0.0005" pos="0 0 -0.0005" type="cylinder" contype="0" conaffinity="2" group="3" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.6 0.6 0.6 0"/>
      <site name="hole_true" size="0.002" pos="-0.0155 -0.013 0" quat="0.340425 0 0 -0.940272" group="4"/>
    </body>
    <body name="wrist_base" pos="0.45 0.1 0.233" quat="0 -1 0 0">
      <body name="flange">
        <joint name="wrist_x" type="slide" armature="1" axis="1 0 0"/>
        <joint name="wrist_y" type="slide" armature="1" axis="0 1 0"/>
        <joint name="wrist_z" type="slide" armature="1"/>
        <joint name="wrist_rx" armature="0.01" axis="1 0 0"/>
        <joint name="wrist_ry" armature="0.01" axis="0 1 0"/>
        <joint name="wrist_rz" armature="0.01"/>
        <geom name="wrist_flange_geom" size="0.0315 0.005" pos="0 0 -0.005" type="cylinder" contype="0" conaffinity="0" rgba="0.3 0.3 0.32 1" mass="0"/>
        <geom name="ft_housing" size="0.0375 0.0175" pos="0 0 0.0175" type="cylinder" contype="0" conaffinity="0" rgba="0.15 0.15 0.17 1" mass="0"/>
        <body name="tool" pos="0 0 0.035">
          <geom name="gripper" size="0.02 0.03 0.015" pos="0 0 0.015" type="box" contype="0" conaffinity="0" rgba="0.25 0.3 0.35 1" mass="0.3"/>
          <site name="ft" size="0.003" group="4"/>
          <site name="peg_nominal" size="0.002" pos="-0.0155 0.013 0.038" quat="0 0.340425 0.940272 0" group="4"/>
          <body name="peg_plate" pos="0 0 0.038" quat="0 1 0 0">
            <geom name="peg_disc" size="0.036 0.004" pos="0 0 0.004" type="cylinder" contype="2" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.2 0.45 0.8 1" density="2700"/>
            <geom name="peg0" size="0.004975 0.02" pos="0 0 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="2700"/>
            <geom name="peg1" size="0.004975 0.02" pos="0.022 0.002 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="2700"/>
            <geom name="peg2" size="0.004975 0.02" pos="0.009 0.021 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="2700"/>
            <geom name="peg3" size="0.004975 0.02" pos="-0.013 0.02 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="2700"/>
            <geom name="peg4" size="0.004975 0.02" pos="-0.023 -0.004 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="2700"/>
            <geom name="peg5" size="0.004975 0.02" pos="-0.008 -0.022 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="2700"/>
            <geom name="peg6" size="0.004975 0.02" pos="0.015 -0.017 -0.02" type="cylinder" conaffinity="0" friction="0.39" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="2700"/>
            <site name="peg_true" size="0.002" pos="-0.0155 -0.013 0" quat="0.340425 0 0 -0.940272" group="4"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="wrist_x" joint="wrist_x" input="pos" biastype="affine" gainprm="200000" biasprm="0 -200000 -2000"/>
    <general name="wrist_y" joint="wrist_y" input="pos" biastype="affine" gainprm="200000" biasprm="0 -200000 -2000"/>
    <general name="wrist_z" joint="wrist_z" input="pos" biastype="affine" gainprm="200000" biasprm="0 -200000 -2000"/>
    <general name="wrist_rx" joint="wrist_rx" input="pos" biastype="affine" gainprm="2000" biasprm="0 -2000 -20"/>
    <general name="wrist_ry" joint="wrist_ry" input="pos" biastype="affine" gainprm="2000" biasprm="0 -2000 -20"/>
    <general name="wrist_rz" joint="wrist_rz" input="pos" biastype="affine" gainprm="2000" biasprm="0 -2000 -20"/>
  </actuator>

  <sensor>
    <force site="ft" name="ft_force"/>
    <torque site="ft" name="ft_torque"/>
  </sensor>
</mujoco>
