"""The PyBullet world: YuMi, table objects, RGB-D camera, skills, demonstrator.

API (what the runtime uses)::

    from sim.scene import load_scene, default_scene, Scene, SceneError   # SceneError(ValueError)
    scene = load_scene("scene.yaml")        # validates: YAML, file, category, overlap, table, reach
    scene = Scene.from_dict(data, source="<x>", check_reach=True)

    from sim.world import SimWorld
    world = SimWorld.create(scene, robot_model="yumi" | "primitive", camera_size=(640, 480),
                            seed=0, slip_probability=0.0)          # blocking; or: await SimWorld.open(...)
    world.object_poses()      -> dict[str, Pose]   body frame, keyed "obj0", "obj1"... (scene order)
    world.object_frames()     -> dict[str, Pose]   grasp frames (sim/objects.py convention)
    world.object_categories() -> dict[str, str]
    world.close()

    from sim.physics import run_physics
    stop = asyncio.Event()
    clock.create_task(run_physics(world, clock, stop), "sim")    # 240 Hz in 1/60 s chunks

    from sim.robot import SimRobot                                # implements bt.robot.Robot
    robot = SimRobot(world, clock)
    await robot.pick(grasp_in_base)        # UnreachableError / GraspMissedError / ObjectSlippedError
    await robot.drop(release_in_base)      # tool pose above the target; then the arm goes home
    await robot.place(place_in_base)
    await robot.open_gripper(); robot.gripper_is_open(); robot.is_holding()   # the last two: cached
    robot.force_slip(); robot.held_object() -> "obj1" | None

    from sim.camera import SimCamera                              # implements vision.camera.Camera
    camera = SimCamera(world, clock, size=(320, 240))
    frame = await camera.capture()         # CameraFrame; segmentation id k = scene object k

    from sim.demonstrator import record_demonstrations
    demo_set = record_demonstrations(scene, n=3, out_dir="demos", seed=0)   # -> DemonstrationSet

Every PyBullet call runs on a worker thread (sim/worker.py); the loop never blocks on PyBullet.
The robot model: the YuMi URDF and meshes of rtb-data (Örebro University, BSD-3; see sim/NOTICE).
"""
