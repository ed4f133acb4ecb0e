"""The PyBullet world: YuMi, table objects, RGB-D camera, skills, demonstrator.

API (what the runtime uses)::

    from sim.scene import load_scene, default_scene, Scene, SceneError   # SceneError(ValueError)
    scene = load_scene("scene.yaml")        # validates: YAML, file, category, overlap, table, reach
    scene = Scene.from_dict(data, source="<x>", check_reach=True)

    from sim.world import SimWorld
    world = SimWorld.create(scene, robot_model="yumi" | "primitive", camera_size=(640, 480),
                            seed=0, slip_probability=0.0,
                            robot_visual="coarse" | "full")     # blocking; or: await SimWorld.open(...)
    # robot_visual: the camera sees the YuMi's coarse collision meshes (default, ~9x cheaper frames)
    # or its fine visual meshes
    world.object_poses()      -> dict[str, Pose]   body frame, keyed "obj0", "obj1"... (scene order)
    world.object_frames()     -> dict[str, Pose]   grasp frames (sim/objects.py convention)
    world.object_categories() -> dict[str, str]
    world.close()

    from sim.physics import run_physics
    stop = asyncio.Event()
    clock.create_task(run_physics(world, clock, stop), "sim")    # 240 Hz in 1/60 s chunks

    from sim.robot import SimRobot                                # implements core.robot.Robot
    robot = SimRobot(world, clock)
    await robot.pick(grasp_in_base, release_hint=None)   # UnreachableError / GraspMissedError / ObjectSlippedError
        # release_hint: where the object goes next (tool pose), if known: the arm chosen reaches both,
        # or UnreachableError before anything moves
    await robot.drop(release_in_base)      # tool pose above the target (raised to clear the rims);
                                           # stops, lets go, waits, retreats straight up, goes home
    await robot.place(place_in_base)
    robot.occludes_camera(); await robot.wait_parked()   # a cancelled skill's empty arm goes home by itself
    await robot.open_gripper(); robot.gripper_is_open(); robot.is_holding()   # the last two: cached
    robot.force_slip(); robot.held_object() -> "obj1" | None

    from sim.camera import SimCamera                              # implements vision.camera.Camera
    camera = SimCamera(world, clock, size=(320, 240))
    frame = await camera.capture()         # CameraFrame; segmentation id k = scene object k

    from sim.demonstrator import record_demonstrations
    demo_set = record_demonstrations(scene, n=3, out_dir="demos", seed=0)   # -> DemonstrationSet

Motion planning, on the kinematics worker: sim/arm_planner.py on the kinematic model alone
(straight IK-tracked lines, joint-space transports kept in a corridor, key poses on the arm's home
branch), sim/skill_planner.py for the skills' routes in the world (grasp choice, collision checks
against a mirror of the objects in the kinematic client).

Every PyBullet call runs on a worker thread (core/worker.py); the loop never blocks on PyBullet.
The robot model: the YuMi URDF and meshes of rtb-data (Örebro University, BSD-3; see sim/NOTICE).
"""

