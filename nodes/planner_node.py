#!/usr/bin/env python3
"""Global planner server: /plan_path (nav_msgs/GetPlan) on the latest costmap; /global_plan.

Plans on the newest /global_costmap, or on /map until one arrives. Cells of
value >= 99 (obstacle or inflated) are blocked; a /map is inflated here by
`inflation_radius`. Where the costmap's free cells do not join start and goal but the
inflated /map's do (what the scan sees fills a corridor), the route is planned on /map
alone (`hybridnav.planning.planner.plan_route`); where neither does, /map inflated by
`narrow_inflation_radius` may (a door the full inflation shuts); where none does, the answer
comes at once. A query the planner gives up on where free cells do join its ends goes to
`fallback_algorithm` (grid A*: complete, and quick where RRT is slow, in narrow passages).
A bad request returns an empty plan and logs one line with the reason; the node never dies
of a request.
"""

from __future__ import annotations

import math
import sys

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan
from rclpy.qos import DurabilityPolicy, QoSProfile

from hybridnav.planning.costmap import Costmap, CostmapConfig
from hybridnav.planning.mark_age import MarkAge
from hybridnav.planning.planner import NARROW_INFLATION, NoPath, narrow_map_costmap, plan_route
from hybridnav.planning.planner_registry import default_replan_timeout, make_planner, query_seed
from hybridnav.world.occupancy import OCCUPIED, Grid
from hybridnav_ros.conversions import costmap_from_msg, grid_from_msg
from hybridnav_ros.diagnostics import OK, WARN
from hybridnav_ros.lifecycle import ManagedNode
from hybridnav_ros.node_main import run_node
from hybridnav_ros.parameters import declare_parameters

PARAMS: dict[str, tuple] = {
    "algorithm": ("rrt", "rrt | rrtconnect | rrtstar | prm | astar"),
    "planning_timeout": (1.0, "seconds the first query for a goal may take"),
    "replan_timeout": (
        -1.0,
        "seconds a re-plan (a query for the same goal as the one before) may take: a re-plan "
        "that finds nothing must not hold a lockstep chain for long (the caller keeps its "
        "plan). Negative: 0.04 s for rrt, rrtconnect and rrtstar; planning_timeout for prm "
        "and astar, whose solvable queries on dynamic_8x8 take 35-80 ms",
    ),
    "fallback_algorithm": (
        "astar",
        "a complete planner for a query the first gave up on within its timeout, where free "
        "cells join the query's ends ('none': no fallback), with planning_timeout",
    ),
    "inflation_radius": (0.35, "inflation applied to /map (a /global_costmap is inflated)"),
    "narrow_inflation_radius": (
        NARROW_INFLATION,
        "where /map inflated by inflation_radius leaves no way between start and goal, plan on "
        "/map inflated by this: a door narrower than twice inflation_radius that the robot "
        "fits through (keep it above the robot's collision distance; 0 disables)",
    ),
    "narrow_seen": (
        False,
        "where /global_costmap's inflation leaves no way, first plan on what the scan sees on "
        "/map inflated by narrow_inflation_radius (a gap beside a box in a corridor), before "
        "planning on /map alone, through it. Off: on the school floor it turns the two "
        "'blocked' timeouts into arrivals but plans beside walkers too (86% -> 76%, "
        "collisions 10% -> 20%; NOTES.md, 2026-12-24)",
    ),
    "narrow_seen_min_age": (
        0.0,
        "with narrow_seen: only what the scan has seen in place this long [s] (sim time) takes "
        "part (a box that stays, not a walker, whose marks move on); the map's own obstacles "
        "always do. 0: every mark",
    ),
    "waypoint_spacing": (0.25, "metres between the plan's waypoints"),
    "seed": (
        0,
        "OMPL's random numbers are seeded from this and the query's start and goal at each "
        "first query for a goal, so an episode plans the same whatever ran before it "
        "(negative: never seeded)",
    ),
    "reuse_tree": (True, "rrt: keep and extend the tree between re-plans to the same goal"),
    "escape_distance": (
        0.3,
        "a start or goal this close [m] to free space, inside the inflation but not in an "
        "obstacle, is planned from / to the nearest free cell (0 disables)",
    ),
}


class PlannerNode(ManagedNode):
    def __init__(self) -> None:
        super().__init__("planner")
        declare_parameters(self, PARAMS)

    def configure(self) -> None:
        p = self.parameters_now(PARAMS)
        algo = str(p["algorithm"])
        self.planner = make_planner(algo, float(p["waypoint_spacing"]), bool(p["reuse_tree"]))
        fallback = str(p["fallback_algorithm"])
        try:
            self.fallback = None if fallback in ("none", algo) else make_planner(fallback)
        except ValueError as exc:
            raise ValueError(f"fallback_algorithm {fallback!r}: {exc} (or 'none')") from exc
        self.timeout = float(p["planning_timeout"])
        self.replan_timeout = float(p["replan_timeout"])
        if self.replan_timeout < 0:
            self.replan_timeout = default_replan_timeout(algo, self.timeout)
        self.last_goal: tuple[float, float] | None = None
        self.seed = int(p["seed"])
        self.inflation = float(p["inflation_radius"])
        self.escape = float(p["escape_distance"])
        self.hard: np.ndarray | None = None  # obstacle cells (None: the costmap's lethal cells)
        self.costmap: Costmap | None = None
        self.map_costmap: Costmap | None = None  # /map alone, inflated: the fallback
        self.narrow = float(p["narrow_inflation_radius"])
        self.narrow_costmap: Costmap | None = None  # /map alone, inflated less: the last try
        self.use_narrow_seen = bool(p["narrow_seen"])
        self.seen_narrow: Costmap | None = None  # the costmap's obstacles inflated less
        self.min_age = float(p["narrow_seen_min_age"])
        self.mark_age = MarkAge()
        self.frame = "map"
        self.from_costmap = False
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(OccupancyGrid, "map", self.on_map, latched)
        self.create_subscription(OccupancyGrid, "global_costmap", self.on_costmap, latched)
        self.pub_plan = self.create_publisher(Path, "global_plan", latched)
        self.create_service(GetPlan, "plan_path", self.on_plan)
        self.calls = 0
        self.diag.add(lambda: (WARN if self.costmap is None else OK,
                               "no map yet" if self.costmap is None else "",
                               {"plans": self.calls, "algorithm": algo}))  # fmt: skip
        self.get_logger().info(
            f"planner '{algo}', timeout {self.timeout:.2f} s, re-plans {self.replan_timeout:.2f} s"
        )

    def on_map(self, msg: OccupancyGrid) -> None:
        grid = grid_from_msg(msg)
        self.map_costmap = Costmap(grid, CostmapConfig(inflation_radius=self.inflation))
        self.narrow_costmap = narrow_map_costmap(grid, self.inflation, self.narrow)
        if not self.from_costmap:
            self.frame = msg.header.frame_id or "map"
            self.costmap = self.map_costmap

    def on_costmap(self, msg: OccupancyGrid) -> None:
        self.costmap, self.hard = costmap_from_msg(msg)
        if self.use_narrow_seen and self.min_age > 0:
            stamp = msg.header.stamp
            self.mark_age.update(self.hard, stamp.sec + stamp.nanosec * 1e-9)
        self.seen_narrow = None  # built again when a query needs it
        self.frame = msg.header.frame_id or "map"
        self.from_costmap = True

    def narrow_seen(self) -> Costmap | None:
        """The costmap's obstacle cells (the map's and what the scan sees, or with
        `narrow_seen_min_age` what it has seen that long) inflated by the narrow radius,
        built once per /global_costmap."""
        if self.seen_narrow is None and self.hard is not None and self.costmap is not None:
            g = self.costmap.static
            cells = self.hard
            on_map = self.map_costmap.static.data == OCCUPIED if self.map_costmap else None
            if self.min_age > 0 and on_map is not None and on_map.shape == cells.shape:
                cells = on_map | (self.hard & self.mark_age.older_than(self.min_age))
            grid = Grid(np.where(cells, OCCUPIED, 0).astype(np.int8), g.resolution, g.origin)
            self.seen_narrow = narrow_map_costmap(grid, self.inflation, self.narrow)
        return self.seen_narrow

    def on_plan(self, req: GetPlan.Request, res: GetPlan.Response) -> GetPlan.Response:
        res.plan.header.frame_id = self.frame
        # stamped like the request's start (the /odom it was planned from), else now
        start_stamp = req.start.header.stamp
        use_start = start_stamp.sec or start_stamp.nanosec
        res.plan.header.stamp = start_stamp if use_start else self.get_clock().now().to_msg()
        reason = None
        for what, pose in (("start", req.start), ("goal", req.goal)):
            fid = pose.header.frame_id
            if fid not in ("", self.frame):
                reason = f"{what} is in frame '{fid}', the planner knows only '{self.frame}'"
        if reason is None and self.costmap is None:
            reason = "no /map or /global_costmap received yet"
        if reason is None:
            start = (req.start.pose.position.x, req.start.pose.position.y)
            goal = (req.goal.pose.position.x, req.goal.pose.position.y)
            replan = self.last_goal is not None and math.dist(goal, self.last_goal) < 1e-6
            self.last_goal = goal
            timeout = self.replan_timeout if replan else self.timeout
            if not replan and self.seed >= 0 and hasattr(self.planner, "reseed"):
                self.planner.reseed(query_seed(self.seed, start, goal))
            try:
                out = plan_route(
                    self.planner, self.costmap, start, goal, timeout, self.escape,
                    self.hard, self.map_costmap, self.fallback, self.timeout, self.narrow_costmap,
                    self.narrow_seen if self.use_narrow_seen and self.from_costmap else None,
                )  # fmt: skip
            except Exception as exc:  # a planner bug must not take the service down
                out = NoPath(f"planner error: {exc!r}")
            self.calls += 1
            if isinstance(out, NoPath):
                reason = out.reason
            else:
                for x, y in out.points:
                    ps = PoseStamped()
                    ps.header = res.plan.header
                    ps.pose.position.x, ps.pose.position.y = float(x), float(y)
                    ps.pose.orientation.w = 1.0
                    res.plan.poses.append(ps)
                self.get_logger().debug(
                    f"plan {self.calls}: {len(out.points)} waypoints, {out.length:.2f} m, "
                    f"{out.planning_time * 1e3:.1f} ms"
                )
        if reason is not None:
            self.get_logger().warning(f"/plan_path: no plan: {reason}")
        else:
            self.pub_plan.publish(res.plan)
        return res


def main(argv: list[str] | None = None) -> int:
    return run_node("planner", PlannerNode, argv)


if __name__ == "__main__":
    sys.exit(main())
