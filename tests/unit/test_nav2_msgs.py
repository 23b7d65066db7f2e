"""The vendored `nav2_msgs` (msgs/nav2_msgs) has Nav2 Jazzy's type hashes: a client built
against ros-jazzy-nav2-msgs talks to our navigator unchanged (DDS matches on the hash)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

SHARE = Path(sys.prefix) / "share" / "nav2_msgs" / "action"
# `type_hashes` of share/nav2_msgs/action/*.json in ros-jazzy-nav2-msgs 1.3.14
JAZZY = {
    "NavigateToPose": ("RIHS01_a56dba8a3234a1215e610180dc703ae25bbf406dded8b54887891c9732857eab"),
    "NavigateToPose_Goal": (
        "RIHS01_22a9dffbd6733011220460bd52edbc7843c8fc86282d40bc7ad3ca176a9dec10"
    ),
    "NavigateToPose_Result": (
        "RIHS01_ddbff7fc6d1e51d774d5defdb8398a57cb23fa8709355002d676408bb4860b85"
    ),
    "NavigateToPose_Feedback": (
        "RIHS01_9ebc544c7d41bd8c6060b191bf9f5e4ddca6c2f61ee9e04fcb62ed5d67218a33"
    ),
    "NavigateToPose_FeedbackMessage": (
        "RIHS01_9d1f6fa2eb975ce733b419ac2e97b134d8ff92b6478b6559feed9a50bdfd82b3"
    ),
    "NavigateToPose_SendGoal": (
        "RIHS01_a4fcb3bee1bf32e21a0e541a943b221aa0826996e2c98f079b47022b256f48b5"
    ),
    "NavigateToPose_GetResult": (
        "RIHS01_c407920357d566771e8882b4ef4d1f1a84ee922d609920ccd57faa6d6e391dc5"
    ),
}


def hashes(action: str) -> dict[str, str]:
    path = SHARE / f"{action}.json"
    if not path.exists():
        pytest.fail(f"{path} missing: run `make setup` (scripts/build_msgs.sh builds msgs/)")
    data = json.loads(path.read_text())
    return {h["type_name"].rsplit("/", 1)[1]: h["hash_string"] for h in data["type_hashes"]}


def test_navigate_to_pose_has_nav2_jazzys_type_hashes() -> None:
    got = hashes("NavigateToPose")
    assert {k: got[k] for k in JAZZY} == JAZZY


def test_navigate_through_poses_has_nav2_jazzys_fields() -> None:
    from nav2_msgs.action import NavigateThroughPoses, NavigateToPose

    assert NavigateToPose.Result.NONE == 0
    fields = NavigateThroughPoses.Goal.get_fields_and_field_types()
    assert fields == {"poses": "sequence<geometry_msgs/PoseStamped>", "behavior_tree": "string"}
    fb = NavigateThroughPoses.Feedback.get_fields_and_field_types()
    assert list(fb) == ["current_pose", "navigation_time", "estimated_time_remaining",
                        "number_of_recoveries", "distance_remaining",
                        "number_of_poses_remaining"]  # fmt: skip
    assert NavigateThroughPoses.Result.get_fields_and_field_types() == {
        "error_code": "uint16", "error_msg": "string"}  # fmt: skip
    assert set(hashes("NavigateThroughPoses")) >= {"NavigateThroughPoses_Goal"}
