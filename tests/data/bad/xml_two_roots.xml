<mujoco/>
<mujoco/>
