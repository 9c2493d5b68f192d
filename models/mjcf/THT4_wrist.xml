<mujoco model="multipih_THT4_wrist">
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
      <geom name="hole0_seg0" size="0.0019371 0.000594107 0.0008" pos="-0.0013129 -0.0026 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg1" size="0.0019371 0.000594107 0.0008" pos="-0.00139764 -0.00195629 -0.0008" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg2" size="0.0019371 0.000594107 0.0008" pos="-0.00164611 -0.00135645 -0.0008" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg3" size="0.0019371 0.000594107 0.0008" pos="-0.00204135 -0.000841353 -0.0008" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg4" size="0.0019371 0.000594107 0.0008" pos="-0.00255645 -0.000446106 -0.0008" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg5" size="0.0019371 0.000594107 0.0008" pos="-0.00315629 -0.000197644 -0.0008" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg6" size="0.0019371 0.000594107 0.0008" pos="-0.0038 -0.000112898 -0.0008" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg7" size="0.0019371 0.000594107 0.0008" pos="-0.00444371 -0.000197644 -0.0008" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg8" size="0.0019371 0.000594107 0.0008" pos="-0.00504355 -0.000446106 -0.0008" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg9" size="0.0019371 0.000594107 0.0008" pos="-0.00555865 -0.000841353 -0.0008" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg10" size="0.0019371 0.000594107 0.0008" pos="-0.00595389 -0.00135645 -0.0008" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg11" size="0.0019371 0.000594107 0.0008" pos="-0.00620236 -0.00195629 -0.0008" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg12" size="0.0019371 0.000594107 0.0008" pos="-0.0062871 -0.0026 -0.0008" quat="0 0 0 1" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg13" size="0.0019371 0.000594107 0.0008" pos="-0.00620236 -0.00324371 -0.0008" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg14" size="0.0019371 0.000594107 0.0008" pos="-0.00595389 -0.00384355 -0.0008" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg15" size="0.0019371 0.000594107 0.0008" pos="-0.00555865 -0.00435865 -0.0008" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg16" size="0.0019371 0.000594107 0.0008" pos="-0.00504355 -0.00475389 -0.0008" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg17" size="0.0019371 0.000594107 0.0008" pos="-0.00444371 -0.00500236 -0.0008" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg18" size="0.0019371 0.000594107 0.0008" pos="-0.0038 -0.0050871 -0.0008" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg19" size="0.0019371 0.000594107 0.0008" pos="-0.00315629 -0.00500236 -0.0008" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg20" size="0.0019371 0.000594107 0.0008" pos="-0.00255645 -0.00475389 -0.0008" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg21" size="0.0019371 0.000594107 0.0008" pos="-0.00204135 -0.00435865 -0.0008" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg22" size="0.0019371 0.000594107 0.0008" pos="-0.00164611 -0.00384355 -0.0008" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole0_seg23" size="0.0019371 0.000594107 0.0008" pos="-0.00139764 -0.00324371 -0.0008" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg0" size="0.00239148 0.000716141 0.0008" pos="0.00654148 -0.0026 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg1" size="0.00239148 0.000716141 0.0008" pos="0.00644126 -0.00183869 -0.0008" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg2" size="0.00239148 0.000716141 0.0008" pos="0.0061474 -0.00112926 -0.0008" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg3" size="0.00239148 0.000716141 0.0008" pos="0.00567994 -0.000520056 -0.0008" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg4" size="0.00239148 0.000716141 0.0008" pos="0.00507074 -5.25997e-05 -0.0008" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg5" size="0.00239148 0.000716141 0.0008" pos="0.00436131 0.000241256 -0.0008" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg6" size="0.00239148 0.000716141 0.0008" pos="0.0036 0.000341485 -0.0008" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg7" size="0.00239148 0.000716141 0.0008" pos="0.00283869 0.000241256 -0.0008" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg8" size="0.00239148 0.000716141 0.0008" pos="0.00212926 -5.25997e-05 -0.0008" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg9" size="0.00239148 0.000716141 0.0008" pos="0.00152006 -0.000520056 -0.0008" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg10" size="0.00239148 0.000716141 0.0008" pos="0.0010526 -0.00112926 -0.0008" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg11" size="0.00239148 0.000716141 0.0008" pos="0.000758744 -0.00183869 -0.0008" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg12" size="0.00239148 0.000716141 0.0008" pos="0.000658515 -0.0026 -0.0008" quat="0 0 0 1" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg13" size="0.00239148 0.000716141 0.0008" pos="0.000758744 -0.00336131 -0.0008" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg14" size="0.00239148 0.000716141 0.0008" pos="0.0010526 -0.00407074 -0.0008" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg15" size="0.00239148 0.000716141 0.0008" pos="0.00152006 -0.00467994 -0.0008" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg16" size="0.00239148 0.000716141 0.0008" pos="0.00212926 -0.0051474 -0.0008" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg17" size="0.00239148 0.000716141 0.0008" pos="0.00283869 -0.00544126 -0.0008" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg18" size="0.00239148 0.000716141 0.0008" pos="0.0036 -0.00554148 -0.0008" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg19" size="0.00239148 0.000716141 0.0008" pos="0.00436131 -0.00544126 -0.0008" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg20" size="0.00239148 0.000716141 0.0008" pos="0.00507074 -0.0051474 -0.0008" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg21" size="0.00239148 0.000716141 0.0008" pos="0.00567994 -0.00467994 -0.0008" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg22" size="0.00239148 0.000716141 0.0008" pos="0.0061474 -0.00407074 -0.0008" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole1_seg23" size="0.00239148 0.000716141 0.0008" pos="0.00644126 -0.00336131 -0.0008" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg0" size="0.00156905 0.000495259 0.0008" pos="0.00451905 0.0034 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg1" size="0.00156905 0.000495259 0.0008" pos="0.00444685 0.00394845 -0.0008" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg2" size="0.00156905 0.000495259 0.0008" pos="0.00423515 0.00445953 -0.0008" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg3" size="0.00156905 0.000495259 0.0008" pos="0.0038984 0.0048984 -0.0008" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg4" size="0.00156905 0.000495259 0.0008" pos="0.00345953 0.00523515 -0.0008" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg5" size="0.00156905 0.000495259 0.0008" pos="0.00294845 0.00544685 -0.0008" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg6" size="0.00156905 0.000495259 0.0008" pos="0.0024 0.00551905 -0.0008" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg7" size="0.00156905 0.000495259 0.0008" pos="0.00185155 0.00544685 -0.0008" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg8" size="0.00156905 0.000495259 0.0008" pos="0.00134047 0.00523515 -0.0008" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg9" size="0.00156905 0.000495259 0.0008" pos="0.000901603 0.0048984 -0.0008" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg10" size="0.00156905 0.000495259 0.0008" pos="0.000564846 0.00445953 -0.0008" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg11" size="0.00156905 0.000495259 0.0008" pos="0.000353152 0.00394845 -0.0008" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg12" size="0.00156905 0.000495259 0.0008" pos="0.000280947 0.0034 -0.0008" quat="0 0 0 1" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg13" size="0.00156905 0.000495259 0.0008" pos="0.000353152 0.00285155 -0.0008" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg14" size="0.00156905 0.000495259 0.0008" pos="0.000564846 0.00234047 -0.0008" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg15" size="0.00156905 0.000495259 0.0008" pos="0.000901603 0.0019016 -0.0008" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg16" size="0.00156905 0.000495259 0.0008" pos="0.00134047 0.00156485 -0.0008" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg17" size="0.00156905 0.000495259 0.0008" pos="0.00185155 0.00135315 -0.0008" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg18" size="0.00156905 0.000495259 0.0008" pos="0.0024 0.00128095 -0.0008" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg19" size="0.00156905 0.000495259 0.0008" pos="0.00294845 0.00135315 -0.0008" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg20" size="0.00156905 0.000495259 0.0008" pos="0.00345953 0.00156485 -0.0008" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg21" size="0.00156905 0.000495259 0.0008" pos="0.0038984 0.0019016 -0.0008" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg22" size="0.00156905 0.000495259 0.0008" pos="0.00423515 0.00234047 -0.0008" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole2_seg23" size="0.00156905 0.000495259 0.0008" pos="0.00444685 0.00285155 -0.0008" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg0" size="0.00156905 0.000495259 0.0008" pos="0.000119053 0.0022 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg1" size="0.00156905 0.000495259 0.0008" pos="4.6848e-05 0.00274845 -0.0008" quat="0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg2" size="0.00156905 0.000495259 0.0008" pos="-0.000164846 0.00325953 -0.0008" quat="0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg3" size="0.00156905 0.000495259 0.0008" pos="-0.000501603 0.0036984 -0.0008" quat="0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg4" size="0.00156905 0.000495259 0.0008" pos="-0.000940474 0.00403515 -0.0008" quat="0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg5" size="0.00156905 0.000495259 0.0008" pos="-0.00145155 0.00424685 -0.0008" quat="0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg6" size="0.00156905 0.000495259 0.0008" pos="-0.002 0.00431905 -0.0008" quat="0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg7" size="0.00156905 0.000495259 0.0008" pos="-0.00254845 0.00424685 -0.0008" quat="0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg8" size="0.00156905 0.000495259 0.0008" pos="-0.00305953 0.00403515 -0.0008" quat="0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg9" size="0.00156905 0.000495259 0.0008" pos="-0.0034984 0.0036984 -0.0008" quat="0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg10" size="0.00156905 0.000495259 0.0008" pos="-0.00383515 0.00325953 -0.0008" quat="0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg11" size="0.00156905 0.000495259 0.0008" pos="-0.00404685 0.00274845 -0.0008" quat="0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg12" size="0.00156905 0.000495259 0.0008" pos="-0.00411905 0.0022 -0.0008" quat="0 0 0 1" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg13" size="0.00156905 0.000495259 0.0008" pos="-0.00404685 0.00165155 -0.0008" quat="-0.130526 0 0 0.991445" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg14" size="0.00156905 0.000495259 0.0008" pos="-0.00383515 0.00114047 -0.0008" quat="-0.258819 0 0 0.965926" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg15" size="0.00156905 0.000495259 0.0008" pos="-0.0034984 0.000701603 -0.0008" quat="-0.382683 0 0 0.92388" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg16" size="0.00156905 0.000495259 0.0008" pos="-0.00305953 0.000364846 -0.0008" quat="-0.5 0 0 0.866025" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg17" size="0.00156905 0.000495259 0.0008" pos="-0.00254845 0.000153152 -0.0008" quat="-0.608761 0 0 0.793353" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg18" size="0.00156905 0.000495259 0.0008" pos="-0.002 8.0947e-05 -0.0008" quat="-0.707107 0 0 0.707107" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg19" size="0.00156905 0.000495259 0.0008" pos="-0.00145155 0.000153152 -0.0008" quat="-0.793353 0 0 0.608761" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg20" size="0.00156905 0.000495259 0.0008" pos="-0.000940474 0.000364846 -0.0008" quat="-0.866025 0 0 0.5" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg21" size="0.00156905 0.000495259 0.0008" pos="-0.000501603 0.000701603 -0.0008" quat="-0.92388 0 0 0.382683" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg22" size="0.00156905 0.000495259 0.0008" pos="-0.000164846 0.00114047 -0.0008" quat="-0.965926 0 0 0.258819" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole3_seg23" size="0.00156905 0.000495259 0.0008" pos="4.6848e-05 0.00165155 -0.0008" quat="-0.991445 0 0 0.130526" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.62 0.64 0.68 1"/>
      <geom name="hole_board0" size="0.00125 0.00125 0.0008" pos="-0.01625 -0.01125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board1" size="0.00125 0.00125 0.0008" pos="-0.01625 0.01125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board2" size="0.005 0.005 0.0008" pos="-0.015 -0.005 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board3" size="0.005 0.005 0.0008" pos="-0.015 0.005 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board4" size="0.0025 0.0025 0.0008" pos="-0.0125 -0.0125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board5" size="0.0025 0.0025 0.0008" pos="-0.0125 0.0125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board6" size="0.00125 0.00125 0.0008" pos="-0.01125 -0.01625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board7" size="0.00125 0.00125 0.0008" pos="-0.01125 0.01625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board8" size="0.00125 0.00125 0.0008" pos="-0.00875 -0.00375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board9" size="0.00125 0.00125 0.0008" pos="-0.00875 -0.00125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board10" size="0.0025 0.0025 0.0008" pos="-0.0075 -0.0075 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board11" size="0.0025 0.0025 0.0008" pos="-0.0075 0.0025 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board12" size="0.0025 0.0025 0.0008" pos="-0.0075 0.0075 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board13" size="0.0003125 0.0003125 0.0008" pos="-0.0071875 -0.0034375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board14" size="0.0003125 0.0003125 0.0008" pos="-0.0071875 -0.0028125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board15" size="0.0003125 0.0003125 0.0008" pos="-0.0071875 -0.0021875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board16" size="0.0003125 0.0003125 0.0008" pos="-0.0071875 -0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board17" size="0.000625 0.000625 0.0008" pos="-0.006875 -0.004375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board18" size="0.000625 0.000625 0.0008" pos="-0.006875 -0.000625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board19" size="0.0003125 0.0003125 0.0008" pos="-0.0065625 -0.0034375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board20" size="0.0003125 0.0003125 0.0008" pos="-0.0065625 -0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board21" size="0.0003125 0.0003125 0.0008" pos="-0.0059375 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board22" size="0.0003125 0.0003125 0.0008" pos="-0.0059375 -0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board23" size="0.005 0.005 0.0008" pos="-0.005 -0.015 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board24" size="0.005 0.005 0.0008" pos="-0.005 0.015 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board25" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board26" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board27" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board28" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board29" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0021875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board30" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0028125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board31" size="0.0003125 0.0003125 0.0008" pos="-0.0046875 0.0034375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board32" size="0.000625 0.000625 0.0008" pos="-0.004375 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board33" size="0.000625 0.000625 0.0008" pos="-0.004375 0.004375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board34" size="0.0003125 0.0003125 0.0008" pos="-0.0040625 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board35" size="0.0003125 0.0003125 0.0008" pos="-0.0040625 0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board36" size="0.00125 0.00125 0.0008" pos="-0.00375 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board37" size="0.0003125 0.0003125 0.0008" pos="-0.0034375 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board38" size="0.0003125 0.0003125 0.0008" pos="-0.0034375 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board39" size="0.000625 0.000625 0.0008" pos="-0.003125 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board40" size="0.0003125 0.0003125 0.0008" pos="-0.0028125 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board41" size="0.0003125 0.0003125 0.0008" pos="-0.0028125 -0.0053125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board42" size="0.0003125 0.0003125 0.0008" pos="-0.0028125 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board43" size="0.0025 0.0025 0.0008" pos="-0.0025 0.0075 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board44" size="0.0003125 0.0003125 0.0008" pos="-0.0021875 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board45" size="0.0003125 0.0003125 0.0008" pos="-0.0015625 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board46" size="0.0003125 0.0003125 0.0008" pos="-0.0015625 -0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board47" size="0.0003125 0.0003125 0.0008" pos="-0.0015625 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board48" size="0.00125 0.00125 0.0008" pos="-0.00125 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board49" size="0.00125 0.00125 0.0008" pos="-0.00125 -0.00625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board50" size="0.0003125 0.0003125 0.0008" pos="-0.0009375 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board51" size="0.000625 0.000625 0.0008" pos="-0.000625 -0.004375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board52" size="0.000625 0.000625 0.0008" pos="-0.000625 -0.003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board53" size="0.000625 0.000625 0.0008" pos="-0.000625 -0.001875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board54" size="0.000625 0.000625 0.0008" pos="-0.000625 -0.000625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board55" size="0.0003125 0.0003125 0.0008" pos="-0.0003125 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board56" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board57" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0040625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board58" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0034375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board59" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0028125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board60" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0021875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board61" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board62" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board63" size="0.0003125 0.0003125 0.0008" pos="0.0003125 -0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board64" size="0.0003125 0.0003125 0.0008" pos="0.0003125 0.0053125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board65" size="0.0003125 0.0003125 0.0008" pos="0.0003125 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board66" size="0.000625 0.000625 0.0008" pos="0.000625 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board67" size="0.000625 0.000625 0.0008" pos="0.000625 -0.005625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board68" size="0.000625 0.000625 0.0008" pos="0.000625 0.000625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board69" size="0.000625 0.000625 0.0008" pos="0.000625 0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board70" size="0.0003125 0.0003125 0.0008" pos="0.0009375 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board71" size="0.0003125 0.0003125 0.0008" pos="0.0009375 -0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board72" size="0.0003125 0.0003125 0.0008" pos="0.0009375 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board73" size="0.00125 0.00125 0.0008" pos="0.00125 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board74" size="0.00125 0.00125 0.0008" pos="0.00125 0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board75" size="0.0003125 0.0003125 0.0008" pos="0.0015625 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board76" size="0.0003125 0.0003125 0.0008" pos="0.0015625 -0.0053125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board77" size="0.0003125 0.0003125 0.0008" pos="0.0015625 0.0003125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board78" size="0.0003125 0.0003125 0.0008" pos="0.0015625 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board79" size="0.0003125 0.0003125 0.0008" pos="0.0015625 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board80" size="0.000625 0.000625 0.0008" pos="0.001875 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board81" size="0.000625 0.000625 0.0008" pos="0.001875 0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board82" size="0.0003125 0.0003125 0.0008" pos="0.0021875 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board83" size="0.0003125 0.0003125 0.0008" pos="0.0021875 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board84" size="0.0003125 0.0003125 0.0008" pos="0.0021875 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board85" size="0.0003125 0.0003125 0.0008" pos="0.0028125 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board86" size="0.0003125 0.0003125 0.0008" pos="0.0028125 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board87" size="0.0003125 0.0003125 0.0008" pos="0.0028125 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board88" size="0.000625 0.000625 0.0008" pos="0.003125 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board89" size="0.000625 0.000625 0.0008" pos="0.003125 0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board90" size="0.0003125 0.0003125 0.0008" pos="0.0034375 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board91" size="0.0003125 0.0003125 0.0008" pos="0.0034375 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board92" size="0.0003125 0.0003125 0.0008" pos="0.0034375 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board93" size="0.00125 0.00125 0.0008" pos="0.00375 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board94" size="0.00125 0.00125 0.0008" pos="0.00375 0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board95" size="0.0003125 0.0003125 0.0008" pos="0.0040625 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board96" size="0.0003125 0.0003125 0.0008" pos="0.0040625 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board97" size="0.0003125 0.0003125 0.0008" pos="0.0040625 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board98" size="0.000625 0.000625 0.0008" pos="0.004375 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board99" size="0.000625 0.000625 0.0008" pos="0.004375 0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board100" size="0.0003125 0.0003125 0.0008" pos="0.0046875 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board101" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0009375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board102" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board103" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0021875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board104" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board105" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0053125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board106" size="0.0003125 0.0003125 0.0008" pos="0.0046875 0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board107" size="0.005 0.005 0.0008" pos="0.005 -0.015 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board108" size="0.005 0.005 0.0008" pos="0.005 0.015 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board109" size="0.0003125 0.0003125 0.0008" pos="0.0053125 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board110" size="0.000625 0.000625 0.0008" pos="0.005625 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board111" size="0.0003125 0.0003125 0.0008" pos="0.0059375 -0.0059375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board112" size="0.0003125 0.0003125 0.0008" pos="0.0059375 -0.0053125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board113" size="0.00125 0.00125 0.0008" pos="0.00625 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board114" size="0.0003125 0.0003125 0.0008" pos="0.0065625 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board115" size="0.000625 0.000625 0.0008" pos="0.006875 -0.006875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board116" size="0.000625 0.000625 0.0008" pos="0.006875 -0.005625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board117" size="0.000625 0.000625 0.0008" pos="0.006875 -0.000625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board118" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0046875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board119" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0040625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board120" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0034375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board121" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0028125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board122" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0021875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board123" size="0.0003125 0.0003125 0.0008" pos="0.0071875 -0.0015625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board124" size="0.0025 0.0025 0.0008" pos="0.0075 0.0025 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board125" size="0.0025 0.0025 0.0008" pos="0.0075 0.0075 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board126" size="0.00125 0.00125 0.0008" pos="0.00875 -0.00875 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board127" size="0.00125 0.00125 0.0008" pos="0.00875 -0.00625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board128" size="0.00125 0.00125 0.0008" pos="0.00875 -0.00375 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board129" size="0.00125 0.00125 0.0008" pos="0.00875 -0.00125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board130" size="0.00125 0.00125 0.0008" pos="0.01125 -0.01625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board131" size="0.00125 0.00125 0.0008" pos="0.01125 0.01625 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board132" size="0.0025 0.0025 0.0008" pos="0.0125 -0.0125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board133" size="0.0025 0.0025 0.0008" pos="0.0125 0.0125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board134" size="0.005 0.005 0.0008" pos="0.015 -0.005 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board135" size="0.005 0.005 0.0008" pos="0.015 0.005 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board136" size="0.00125 0.00125 0.0008" pos="0.01625 -0.01125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_board137" size="0.00125 0.00125 0.0008" pos="0.01625 0.01125 -0.0008" type="box" contype="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.22 0.45 0.25 1"/>
      <geom name="hole_top_surface" size="0.02 0.0005" pos="0 0 -0.0005" type="cylinder" contype="0" conaffinity="2" group="3" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.6 0.6 0.6 0"/>
      <site name="hole_true" size="0.002" pos="-0.0001 -0.0026 0" quat="0.707107 0 0 -0.707107" group="4"/>
    </body>
    <body name="wrist_base" pos="0.45 0.1 0.1945" quat="0 -1 0 0">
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
          <site name="peg_nominal" size="0.002" pos="-0.0001 0.0026 0.036" quat="0 0.707107 0.707107 0" group="4"/>
          <body name="peg_plate" pos="0 0 0.036" quat="0 1 0 0">
            <geom name="peg_disc" size="0.0065 0.003" pos="0 0 0.003" type="cylinder" contype="2" conaffinity="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.2 0.45 0.8 1" density="1800"/>
            <geom name="peg0" size="0.0004 0.00175" pos="-0.0038 -0.0026 -0.00175" type="cylinder" conaffinity="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="1800"/>
            <geom name="peg1" size="0.0004 0.00175" pos="0.0036 -0.0026 -0.00175" type="cylinder" conaffinity="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.55 0.1 1" density="1800"/>
            <geom name="peg2" size="0.0004 0.00175" pos="0.0024 0.0034 -0.00175" type="cylinder" conaffinity="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1800"/>
            <geom name="peg3" size="0.0004 0.00175" pos="-0.002 0.0022 -0.00175" type="cylinder" conaffinity="0" friction="0.3" solref="0.004" solimp="0.1 0.9995 5e-06" rgba="0.95 0.8 0.2 1" density="1800"/>
            <site name="peg_true" size="0.002" pos="-0.0001 -0.0026 0" quat="0.707107 0 0 -0.707107" group="4"/>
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
