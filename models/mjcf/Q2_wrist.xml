<mujoco model="multipih_Q2_wrist">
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
      <geom name="hole0_seg0" size="0.005 0.00216065 0.0145" pos="0.03609 0 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg1" size="0.005 0.00216065 0.0145" pos="0.0357121 0.0028703 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg2" size="0.005 0.00216065 0.0145" pos="0.0346042 0.005545 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg3" size="0.005 0.00216065 0.0145" pos="0.0328418 0.00784181 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg4" size="0.005 0.00216065 0.0145" pos="0.030545 0.00960422 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg5" size="0.005 0.00216065 0.0145" pos="0.0278703 0.0107121 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg6" size="0.005 0.00216065 0.0145" pos="0.025 0.01109 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg7" size="0.005 0.00216065 0.0145" pos="0.0221297 0.0107121 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg8" size="0.005 0.00216065 0.0145" pos="0.019455 0.00960422 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg9" size="0.005 0.00216065 0.0145" pos="0.0171582 0.00784181 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg10" size="0.005 0.00216065 0.0145" pos="0.0153958 0.005545 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg11" size="0.005 0.00216065 0.0145" pos="0.0142879 0.0028703 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg12" size="0.005 0.00216065 0.0145" pos="0.01391 0 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg13" size="0.005 0.00216065 0.0145" pos="0.0142879 -0.0028703 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg14" size="0.005 0.00216065 0.0145" pos="0.0153958 -0.005545 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg15" size="0.005 0.00216065 0.0145" pos="0.0171582 -0.00784181 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg16" size="0.005 0.00216065 0.0145" pos="0.019455 -0.00960422 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg17" size="0.005 0.00216065 0.0145" pos="0.0221297 -0.0107121 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg18" size="0.005 0.00216065 0.0145" pos="0.025 -0.01109 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg19" size="0.005 0.00216065 0.0145" pos="0.0278703 -0.0107121 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg20" size="0.005 0.00216065 0.0145" pos="0.030545 -0.00960422 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg21" size="0.005 0.00216065 0.0145" pos="0.0328418 -0.00784181 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg22" size="0.005 0.00216065 0.0145" pos="0.0346042 -0.005545 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg23" size="0.005 0.00216065 0.0145" pos="0.0357121 -0.0028703 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg0" size="0.005 0.00216065 0.0145" pos="0.02309 0.022 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg1" size="0.005 0.00216065 0.0145" pos="0.0227121 0.0248703 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg2" size="0.005 0.00216065 0.0145" pos="0.0216042 0.027545 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg3" size="0.005 0.00216065 0.0145" pos="0.0198418 0.0298418 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg4" size="0.005 0.00216065 0.0145" pos="0.017545 0.0316042 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg5" size="0.005 0.00216065 0.0145" pos="0.0148703 0.0327121 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg6" size="0.005 0.00216065 0.0145" pos="0.012 0.03309 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg7" size="0.005 0.00216065 0.0145" pos="0.0091297 0.0327121 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg8" size="0.005 0.00216065 0.0145" pos="0.006455 0.0316042 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg9" size="0.005 0.00216065 0.0145" pos="0.00415819 0.0298418 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg10" size="0.005 0.00216065 0.0145" pos="0.00239578 0.027545 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg11" size="0.005 0.00216065 0.0145" pos="0.00128788 0.0248703 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg12" size="0.005 0.00216065 0.0145" pos="0.00091 0.022 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg13" size="0.005 0.00216065 0.0145" pos="0.00128788 0.0191297 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg14" size="0.005 0.00216065 0.0145" pos="0.00239578 0.016455 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg15" size="0.005 0.00216065 0.0145" pos="0.00415819 0.0141582 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg16" size="0.005 0.00216065 0.0145" pos="0.006455 0.0123958 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg17" size="0.005 0.00216065 0.0145" pos="0.0091297 0.0112879 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg18" size="0.005 0.00216065 0.0145" pos="0.012 0.01091 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg19" size="0.005 0.00216065 0.0145" pos="0.0148703 0.0112879 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg20" size="0.005 0.00216065 0.0145" pos="0.017545 0.0123958 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg21" size="0.005 0.00216065 0.0145" pos="0.0198418 0.0141582 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg22" size="0.005 0.00216065 0.0145" pos="0.0216042 0.016455 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg23" size="0.005 0.00216065 0.0145" pos="0.0227121 0.0191297 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg0" size="0.005 0.00216065 0.0145" pos="-0.00191 0.023 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg1" size="0.005 0.00216065 0.0145" pos="-0.00228788 0.0258703 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg2" size="0.005 0.00216065 0.0145" pos="-0.00339578 0.028545 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg3" size="0.005 0.00216065 0.0145" pos="-0.00515819 0.0308418 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg4" size="0.005 0.00216065 0.0145" pos="-0.007455 0.0326042 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg5" size="0.005 0.00216065 0.0145" pos="-0.0101297 0.0337121 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg6" size="0.005 0.00216065 0.0145" pos="-0.013 0.03409 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg7" size="0.005 0.00216065 0.0145" pos="-0.0158703 0.0337121 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg8" size="0.005 0.00216065 0.0145" pos="-0.018545 0.0326042 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg9" size="0.005 0.00216065 0.0145" pos="-0.0208418 0.0308418 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg10" size="0.005 0.00216065 0.0145" pos="-0.0226042 0.028545 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg11" size="0.005 0.00216065 0.0145" pos="-0.0237121 0.0258703 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg12" size="0.005 0.00216065 0.0145" pos="-0.02409 0.023 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg13" size="0.005 0.00216065 0.0145" pos="-0.0237121 0.0201297 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg14" size="0.005 0.00216065 0.0145" pos="-0.0226042 0.017455 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg15" size="0.005 0.00216065 0.0145" pos="-0.0208418 0.0151582 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg16" size="0.005 0.00216065 0.0145" pos="-0.018545 0.0133958 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg17" size="0.005 0.00216065 0.0145" pos="-0.0158703 0.0122879 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg18" size="0.005 0.00216065 0.0145" pos="-0.013 0.01191 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg19" size="0.005 0.00216065 0.0145" pos="-0.0101297 0.0122879 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg20" size="0.005 0.00216065 0.0145" pos="-0.007455 0.0133958 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg21" size="0.005 0.00216065 0.0145" pos="-0.00515819 0.0151582 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg22" size="0.005 0.00216065 0.0145" pos="-0.00339578 0.017455 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg23" size="0.005 0.00216065 0.0145" pos="-0.00228788 0.0201297 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg0" size="0.005 0.00216065 0.0145" pos="-0.01491 0.002 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg1" size="0.005 0.00216065 0.0145" pos="-0.0152879 0.0048703 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg2" size="0.005 0.00216065 0.0145" pos="-0.0163958 0.007545 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg3" size="0.005 0.00216065 0.0145" pos="-0.0181582 0.00984181 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg4" size="0.005 0.00216065 0.0145" pos="-0.020455 0.0116042 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg5" size="0.005 0.00216065 0.0145" pos="-0.0231297 0.0127121 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg6" size="0.005 0.00216065 0.0145" pos="-0.026 0.01309 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg7" size="0.005 0.00216065 0.0145" pos="-0.0288703 0.0127121 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg8" size="0.005 0.00216065 0.0145" pos="-0.031545 0.0116042 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg9" size="0.005 0.00216065 0.0145" pos="-0.0338418 0.00984181 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg10" size="0.005 0.00216065 0.0145" pos="-0.0356042 0.007545 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg11" size="0.005 0.00216065 0.0145" pos="-0.0367121 0.0048703 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg12" size="0.005 0.00216065 0.0145" pos="-0.03709 0.002 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg13" size="0.005 0.00216065 0.0145" pos="-0.0367121 -0.000870303 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg14" size="0.005 0.00216065 0.0145" pos="-0.0356042 -0.003545 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg15" size="0.005 0.00216065 0.0145" pos="-0.0338418 -0.00584181 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg16" size="0.005 0.00216065 0.0145" pos="-0.031545 -0.00760422 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg17" size="0.005 0.00216065 0.0145" pos="-0.0288703 -0.00871212 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg18" size="0.005 0.00216065 0.0145" pos="-0.026 -0.00909 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg19" size="0.005 0.00216065 0.0145" pos="-0.0231297 -0.00871212 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg20" size="0.005 0.00216065 0.0145" pos="-0.020455 -0.00760422 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg21" size="0.005 0.00216065 0.0145" pos="-0.0181582 -0.00584181 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg22" size="0.005 0.00216065 0.0145" pos="-0.0163958 -0.003545 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg23" size="0.005 0.00216065 0.0145" pos="-0.0152879 -0.000870303 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg0" size="0.005 0.00216065 0.0145" pos="-0.00091 -0.023 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg1" size="0.005 0.00216065 0.0145" pos="-0.00128788 -0.0201297 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg2" size="0.005 0.00216065 0.0145" pos="-0.00239578 -0.017455 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg3" size="0.005 0.00216065 0.0145" pos="-0.00415819 -0.0151582 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg4" size="0.005 0.00216065 0.0145" pos="-0.006455 -0.0133958 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg5" size="0.005 0.00216065 0.0145" pos="-0.0091297 -0.0122879 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg6" size="0.005 0.00216065 0.0145" pos="-0.012 -0.01191 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg7" size="0.005 0.00216065 0.0145" pos="-0.0148703 -0.0122879 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg8" size="0.005 0.00216065 0.0145" pos="-0.017545 -0.0133958 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg9" size="0.005 0.00216065 0.0145" pos="-0.0198418 -0.0151582 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg10" size="0.005 0.00216065 0.0145" pos="-0.0216042 -0.017455 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg11" size="0.005 0.00216065 0.0145" pos="-0.0227121 -0.0201297 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg12" size="0.005 0.00216065 0.0145" pos="-0.02309 -0.023 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg13" size="0.005 0.00216065 0.0145" pos="-0.0227121 -0.0258703 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg14" size="0.005 0.00216065 0.0145" pos="-0.0216042 -0.028545 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg15" size="0.005 0.00216065 0.0145" pos="-0.0198418 -0.0308418 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg16" size="0.005 0.00216065 0.0145" pos="-0.017545 -0.0326042 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg17" size="0.005 0.00216065 0.0145" pos="-0.0148703 -0.0337121 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg18" size="0.005 0.00216065 0.0145" pos="-0.012 -0.03409 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg19" size="0.005 0.00216065 0.0145" pos="-0.0091297 -0.0337121 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg20" size="0.005 0.00216065 0.0145" pos="-0.006455 -0.0326042 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg21" size="0.005 0.00216065 0.0145" pos="-0.00415819 -0.0308418 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg22" size="0.005 0.00216065 0.0145" pos="-0.00239578 -0.028545 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole4_seg23" size="0.005 0.00216065 0.0145" pos="-0.00128788 -0.0258703 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg0" size="0.005 0.00216065 0.0145" pos="0.02609 -0.021 -0.0145" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg1" size="0.005 0.00216065 0.0145" pos="0.0257121 -0.0181297 -0.0145" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg2" size="0.005 0.00216065 0.0145" pos="0.0246042 -0.015455 -0.0145" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg3" size="0.005 0.00216065 0.0145" pos="0.0228418 -0.0131582 -0.0145" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg4" size="0.005 0.00216065 0.0145" pos="0.020545 -0.0113958 -0.0145" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg5" size="0.005 0.00216065 0.0145" pos="0.0178703 -0.0102879 -0.0145" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg6" size="0.005 0.00216065 0.0145" pos="0.015 -0.00991 -0.0145" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg7" size="0.005 0.00216065 0.0145" pos="0.0121297 -0.0102879 -0.0145" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg8" size="0.005 0.00216065 0.0145" pos="0.009455 -0.0113958 -0.0145" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg9" size="0.005 0.00216065 0.0145" pos="0.00715819 -0.0131582 -0.0145" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg10" size="0.005 0.00216065 0.0145" pos="0.00539578 -0.015455 -0.0145" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg11" size="0.005 0.00216065 0.0145" pos="0.00428788 -0.0181297 -0.0145" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg12" size="0.005 0.00216065 0.0145" pos="0.00391 -0.021 -0.0145" quat="0 0 0 1" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg13" size="0.005 0.00216065 0.0145" pos="0.00428788 -0.0238703 -0.0145" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg14" size="0.005 0.00216065 0.0145" pos="0.00539578 -0.026545 -0.0145" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg15" size="0.005 0.00216065 0.0145" pos="0.00715819 -0.0288418 -0.0145" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg16" size="0.005 0.00216065 0.0145" pos="0.009455 -0.0306042 -0.0145" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg17" size="0.005 0.00216065 0.0145" pos="0.0121297 -0.0317121 -0.0145" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg18" size="0.005 0.00216065 0.0145" pos="0.015 -0.03209 -0.0145" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg19" size="0.005 0.00216065 0.0145" pos="0.0178703 -0.0317121 -0.0145" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg20" size="0.005 0.00216065 0.0145" pos="0.020545 -0.0306042 -0.0145" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg21" size="0.005 0.00216065 0.0145" pos="0.0228418 -0.0288418 -0.0145" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg22" size="0.005 0.00216065 0.0145" pos="0.0246042 -0.026545 -0.0145" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole5_seg23" size="0.005 0.00216065 0.0145" pos="0.0257121 -0.0238703 -0.0145" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole_bottom" size="0.052 0.005" pos="0 0 -0.034" type="cylinder" contype="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.5 0.52 0.56 1"/>
      <geom name="hole_top_surface" size="0.052 0.0005" pos="0 0 -0.0005" type="cylinder" contype="0" conaffinity="2" group="3" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.6 0.6 0.6 0"/>
      <site name="hole_true" size="0.002" pos="-0.0195 0.0125 0" quat="0.273619 0 0 0.961838" group="4"/>
    </body>
    <body name="wrist_base" pos="0.45 0.1 0.22" quat="0 -1 0 0">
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
          <site name="peg_nominal" size="0.002" pos="-0.0195 -0.0125 0.04" quat="0 0.273619 -0.961838 0" group="4"/>
          <body name="peg_plate" pos="0 0 0.04" quat="0 1 0 0">
            <geom name="peg_disc" size="0.036 0.005" pos="0 0 0.005" type="cylinder" contype="2" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.2 0.45 0.8 1" density="1200"/>
            <geom name="peg0" size="0.00598 0.0125" pos="0.025 0 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1200"/>
            <geom name="peg1" size="0.00598 0.0125" pos="0.012 0.022 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1200"/>
            <geom name="peg2" size="0.00598 0.0125" pos="-0.013 0.023 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="1200"/>
            <geom name="peg3" size="0.00598 0.0125" pos="-0.026 0.002 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="1200"/>
            <geom name="peg4" size="0.00598 0.0125" pos="-0.012 -0.023 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1200"/>
            <geom name="peg5" size="0.00598 0.0125" pos="0.015 -0.021 -0.0125" type="cylinder" conaffinity="0" friction="0.41" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1200"/>
            <site name="peg_true" size="0.002" pos="-0.0195 0.0125 0" quat="0.273619 0 0 0.961838" group="4"/>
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
