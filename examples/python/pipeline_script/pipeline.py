"""The demo cell's picking cycle as a pipeline script.

Packed as pipeline.py beside pipeline.json, this script drives the cycle instead of
pipeline.json's steps list; the services stay those pipeline.json binds. Code in an archive runs
only when the user trusts it (examples/python/pipeline_script.py packs and runs it):

    pdk validate demo_script.pdk                       # says it holds code, with its SHA-256
    pdk run demo_script.pdk --trust-script SHA256 --cycles 3
"""

import pickingdk

# What a grasp that cannot be planned raises: the next grasp is tried, as the runner does.
NOT_PLANNABLE = (pickingdk.PlanningFailedError, pickingdk.UnreachableError,
                 pickingdk.CollisionError)


def run(cell, cycles):
    """Picks until `cycles` cycles ran (0: until the bin is empty or nothing is pickable)."""
    while cycles == 0 or cell.cycle < cycles:
        cell.begin_cycle()
        frame = cell.capture()
        poses = cell.localize(frame)
        if not poses:
            cell.end_cycle("bin_empty")
            return
        steps = None
        for grasp in cell.grasp(frame, poses)[:8]:
            try:
                steps = cell.plan(grasp)  # every step of pipeline.json, before anything moves
                break
            except NOT_PLANNABLE as error:
                cell.log(f"part {grasp['object_id']}: {error.message}")
        if steps is None:
            cell.end_cycle("no_grasp", f"none of {len(poses)} parts has a plannable grasp")
            return
        try:
            for step in steps:
                cell.move(step)
                cell.tool(step)  # grip at the pick, release at the drop
        except pickingdk.LostPartError as error:
            cell.service("gripper_control").release()
            cell.end_cycle("pick_failed", error.message)
            continue
        cell.end_cycle("picked", f"part {steps[0].object_id}")
