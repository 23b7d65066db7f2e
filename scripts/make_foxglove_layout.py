#!/usr/bin/env python3
"""Writes config/foxglove_layout.json, the Foxglove layout for the live view and the bags:
a top-down 3D view (map, costmap, scan, robot, plan, goal, obstacles), the commands before
and after the collision monitor, and the episode results. Built with foxglove-sdk's
layout types, so a change here is a change of code, not of a hand-edited export."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import foxglove.layouts as fl

OUT = Path(__file__).resolve().parents[1] / "config" / "foxglove_layout.json"


def layout() -> fl.Layout:
    topics = {
        "/map": fl.BaseRendererRosOccupancyGridTopicSettings(visible=True, color_mode="map"),
        "/global_costmap": fl.BaseRendererRosOccupancyGridTopicSettings(
            visible=True, color_mode="costmap", alpha=0.35
        ),
        "/scan": fl.BaseRendererLaserScanTopicSettings(
            visible=True, point_size=4.0, color_mode="flat", flat_color="#ff5050"
        ),
        "/global_plan": fl.BaseRendererPosesTopicSettings(
            visible=True, type="line", line_width=0.03
        ),
        "/navigation/goal": fl.BaseRendererPoseTopicSettings(visible=True),
        "/odom": fl.BaseRendererPoseTopicSettings(visible=True),
        "/sim/obstacles": fl.BaseRendererRosMarkerTopicSettings(visible=True),
    }
    view = fl.ThreeDeePanel(
        title="map, scan, plan, obstacles",
        config=fl.ThreeDeeConfig(
            follow_tf="map",
            topics=topics,
            camera_state=fl.ThreeDeeCameraState(
                distance=12.0, perspective=False, phi=0.0, target=(0.0, 0.0, 0.0)
            ),
        ),
    )
    commands = fl.PlotPanel(
        title="commands: policy (/cmd_vel_nav) and sent (/cmd_vel)",
        config=fl.PlotConfig(
            paths=[
                fl.PlotSeries(value="/cmd_vel_nav.linear.x"),
                fl.PlotSeries(value="/cmd_vel.linear.x"),
                fl.PlotSeries(value="/cmd_vel_nav.angular.z"),
                fl.PlotSeries(value="/cmd_vel.angular.z"),
            ]
        ),
    )
    results = fl.RawMessagesPanel(
        title="episode results", config=fl.RawMessagesConfig(topic_path="/navigation/result")
    )
    side = fl.SplitContainer(
        direction="column",
        items=[
            fl.SplitItem(proportion=1, content=commands),
            fl.SplitItem(proportion=1, content=results),
        ],
    )
    return fl.Layout(
        content=fl.SplitContainer(
            direction="row",
            items=[
                fl.SplitItem(proportion=2, content=view),
                fl.SplitItem(proportion=1, content=side),
            ],
        )
    )


def layout_text() -> str:
    return json.dumps(json.loads(layout().to_json()), indent=1) + "\n"


def main() -> int:
    OUT.write_text(layout_text())
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
