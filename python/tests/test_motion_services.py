"""Path planning, robot and gripper services called from Python (the demo cell, virtual)."""

import numpy as np
import pytest

import pickingdk


@pytest.fixture()
def cell_services(demo_archive):
    archive = pickingdk.open_archive(demo_archive)  # one simulated cell for all of them
    camera = pickingdk.create("capture3d", "VirtualCapture",
                              {"part_count": 3, "resolution_scale": 0.25}, archive=archive)
    camera.capture3d()  # drops the pile the gripper can touch
    robot = pickingdk.create("robot_control", "VirtualRobotControl", archive=archive)
    planner = pickingdk.create("path_planning", "OMPLPlanner", archive=archive)
    gripper = pickingdk.create("gripper_control", "VirtualGripper", archive=archive)
    return archive.cell, robot, planner, gripper


def test_plan_and_execute_a_motion(cell_services):
    cell, robot, planner, _ = cell_services
    start = robot.joint_state()
    assert len(start) == len(cell["home_joints"])
    trajectory = planner.plan(start, cell["drop_joints"], budget_ms=3000)
    n, dof = trajectory["positions"].shape
    assert n >= 2 and dof == len(start)
    assert trajectory["time"].shape == (n,) and np.all(np.diff(trajectory["time"]) >= 0)
    assert np.allclose(trajectory["positions"][-1], cell["drop_joints"], atol=1e-6)
    done = robot.execute(trajectory)
    assert np.allclose(done["joints"], cell["drop_joints"], atol=1e-3)
    assert np.allclose(robot.joint_state(), cell["drop_joints"], atol=1e-3)
    assert done["seconds"] == pytest.approx(trajectory["time"][-1], rel=0.2, abs=0.1)


def test_typed_errors_from_the_motion_services(cell_services):
    _, robot, planner, gripper = cell_services
    far = np.eye(4)
    far[:3, 3] = [10.0, 0.0, 1.0]  # ten metres away
    with pytest.raises(pickingdk.UnreachableError):
        planner.plan(robot.joint_state(), far)
    with pytest.raises(pickingdk.InvalidParameterError):
        planner.plan(robot.joint_state(), far, motion="sideways")
    assert gripper.tool_state()["holding"] is False
    with pytest.raises(pickingdk.LostPartError):
        gripper.grip()  # the tool is in the air at home: nothing to grip
    with pytest.raises(pickingdk.UnsupportedError):
        gripper.plan(robot.joint_state(), far)
