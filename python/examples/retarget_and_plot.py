"""Load a robot, retarget a human motion onto it and plot the result (docs/python.md).

    PYTHONPATH=build/release/python python3 python/examples/retarget_and_plot.py [MOTION] [--robot FILE] [--out FILE.png]

MOTION is an embedded motion (wave, dance, swim; default wave) or a BVH file; FILE an MJCF or URDF
robot with a curation in data/curation (default: lego's 20-joint test humanoid). Prints the
scores; with matplotlib, plots the joint trajectory and the right wrist's IK targets against where
the robot put it, into FILE.png (default: retarget.png). Without matplotlib it says so and skips
the plot.
"""
import argparse

import lego


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("motion", nargs="?", default="wave", help="wave, dance, swim or a BVH file (default: wave)")
    parser.add_argument("--robot", help="an MJCF or URDF file (default: the test humanoid)")
    parser.add_argument("--out", default="retarget.png", help="where the plot goes (default: retarget.png)")
    args = parser.parse_args()

    if args.robot:
        robot = lego.load_robot(args.robot)
        print(f"{robot.name}: {robot.model.num_joints} joints, scored as the design decode(encode(robot))")
    else:
        robot = lego.humanoid()
        print(f"the test humanoid: {robot.num_joints} joints")
    result = lego.retarget(robot, args.motion)
    print(f"{args.motion}: {result.num_frames} frames, PA-MPJPE {result.pa_mpjpe_mm:.2f} mm, N_tot {result.n_tot}, "
          f"J {result.objective:.2f}, IK frames not converged {result.ik_not_converged}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: skipping the plot")
        return
    motion = lego.load_motion(args.motion) if not args.motion.endswith(".bvh") else lego.load_human_motion(args.motion)
    t = [f * motion.frame_time for f in range(result.num_frames)]
    wrist = lego.joi_names.index("r_wrist")
    fig, (joints, path) = plt.subplots(1, 2, figsize=(11, 4))
    joints.plot(t, result.joints)
    joints.set(xlabel="time (s)", ylabel="joint angle (rad)", title=f"{result.joints.shape[1]} joints")
    path.plot(result.targets[:, wrist, 0], result.targets[:, wrist, 2], "k:", label="IK target")
    path.plot(result.robot_joi[:, wrist, 0], result.robot_joi[:, wrist, 2], label="robot")
    path.set(xlabel="x, forward", ylabel="z, up", title="right wrist", aspect="equal")
    path.legend()
    fig.suptitle(f"{args.motion}: PA-MPJPE {result.pa_mpjpe_mm:.1f} mm")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
