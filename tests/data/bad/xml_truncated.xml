<mujoco model="t">
  <worldbody>
    <body name="a">
