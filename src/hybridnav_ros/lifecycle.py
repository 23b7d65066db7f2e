"""The navigation nodes as managed (lifecycle) nodes, as Nav2's are: built unconfigured,
`configure` reads the parameters and builds the node (publishers, subscriptions, the
policy, the planner), `activate` lets it act, `deactivate` stops it acting, `cleanup`
destroys what `configure` built. A lifecycle manager (the launcher, `lifecycle_manager`)
drives the transitions in order through each node's `~/change_state` service.

What "not acting" means, as in Nav2: the publishers made in `configure` are lifecycle
publishers, silent until `activate`; the timers made there tick only while the node is
active, its services answer with their empty response until then, and its action
server (the navigator's) refuses goals. Subscriptions run in every state, so that the
node's view is current when it is activated and a latched message (the map, tf_static)
that arrives while it is inactive is kept, not lost. Made at `configure`, they have
matched their publishers by the time the manager activates the graph, so the first
message after activation reaches every node (the launcher used to poll the graph and send
a reset again when a node had missed it). The node's `/diagnostics` status, made before
`configure`, reports the lifecycle state in every state.

`autostart` (default true) configures and activates the node as it starts, so that a node
run by hand acts at once; the launcher starts its nodes with `autostart:=false` and brings
them up itself, as Nav2's lifecycle manager with its own `autostart`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

from hybridnav_ros.diagnostics import OK, WARN, Diagnostics

AUTOSTART_DOC = (
    "configure and activate this node as it starts (false: wait for a lifecycle manager, "
    "as the launcher is, to drive it through ~/change_state)"
)
T = TypeVar("T")
LIFECYCLE_PARAMS: dict[str, tuple] = {"autostart": (True, AUTOSTART_DOC)}


class ManagedNode(LifecycleNode):
    """A lifecycle node whose subclass builds itself in `configure()` (raise ValueError, or
    any exception, to fail the transition with a reason) and may add `on_active()` and
    `on_inactive()` hooks."""

    _configuring = False  # a class default: rclpy's Node.__init__ makes publishers already

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        d = ParameterDescriptor(description=f"{AUTOSTART_DOC} (read at start-up)", read_only=True)
        self.autostart = bool(self.declare_parameter("autostart", True, d).value)
        self.state_label = "unconfigured"
        self.configure_error: Exception | None = None
        self._built: dict[str, list] = {}
        self._owned: list[Any] = []
        self.diag = Diagnostics(self)
        self.diag.add(self._lifecycle_status)
        self._own_extras = len(self.diag.extras)  # the node's own, added at configure, go

    @property
    def active(self) -> bool:
        return self.state_label == "active"

    # -- what a subclass provides -----------------------------------------------------------
    def configure(self) -> None:
        """Build the node (called once per configure transition)."""

    def own(self, thing: T) -> T:
        """Keep `thing` (a TfBuffer, a LatestSample: anything with `destroy()` holding handles
        the node does not list) until cleanup, which destroys it."""
        self._owned.append(thing)
        return thing

    def parameters_now(self, table: dict[str, tuple]) -> dict[str, object]:
        """The current values of the parameters of `table` (declared in the constructor, so
        `ros2 param` shows them in every state; read at configure)."""
        return {name: self.get_parameter(name).value for name in table}

    def on_active(self) -> None:
        """Called after activation (the node now acts)."""

    def on_inactive(self) -> None:
        """Called after deactivation (the node no longer acts): e.g. command a stop."""

    # -- managed entities -------------------------------------------------------------------
    def _gate(self, callback: Callable, answer: bool = False) -> Callable:
        if not self._configuring:
            return callback
        if answer:  # a service: (request, response) -> response

            def gated_service(req: Any, res: Any) -> Any:
                return callback(req, res) if self.active else res

            return gated_service

        def gated(*args: Any) -> Any:
            if self.active:
                return callback(*args)
            return None

        return gated

    def create_publisher(self, *args, **kwargs):
        if not self._configuring:
            return super().create_publisher(*args, **kwargs)
        return self.create_lifecycle_publisher(*args, **kwargs)

    def create_timer(self, timer_period_sec, callback, *args, **kwargs):
        return super().create_timer(timer_period_sec, self._gate(callback), *args, **kwargs)

    def create_service(self, srv_type, srv_name, callback, **kwargs):
        return super().create_service(srv_type, srv_name, self._gate(callback, True), **kwargs)

    # -- the transitions --------------------------------------------------------------------
    def _entities(self) -> dict[str, list]:
        return {
            "publishers": list(self.publishers),
            "subscriptions": list(self.subscriptions),
            "clients": list(self.clients),
            "services": list(self.services),
            "timers": list(self.timers),
            "waitables": list(self.waitables),
        }

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        before = self._entities()
        self._configuring, self.configure_error = True, None
        try:
            self.configure()
        except Exception as exc:  # the reason goes to the log and to whoever configures
            self.configure_error = exc
            self.get_logger().error(f"configure failed: {exc}")
        finally:
            self._configuring = False
            self._built = self._new_since(before)
        if self.configure_error is not None:
            self._destroy_built()
            return TransitionCallbackReturn.FAILURE
        self.state_label = "inactive"
        return TransitionCallbackReturn.SUCCESS

    def _new_since(self, before: dict[str, list]) -> dict[str, list]:
        now = self._entities()
        return {k: [e for e in now[k] if not any(e is b for b in before[k])] for k in now}

    def _destroy_built(self) -> None:
        destroy = {
            "publishers": self.destroy_lifecycle_publisher,
            "subscriptions": self.destroy_subscription,
            "clients": self.destroy_client,
            "services": self.destroy_service,
            "timers": self.destroy_timer,
        }
        for kind, entities in self._built.items():
            for e in entities:
                if kind == "waitables":  # an action server removes itself from the node
                    e.destroy()
                else:
                    destroy[kind](e)
        self._built = {}
        self._destroy_owned()
        del self.diag.extras[self._own_extras :]
        self.diag.counts.clear()

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        super().on_activate(state)  # the lifecycle publishers speak from now on
        self.state_label = "active"
        self.on_active()
        return TransitionCallbackReturn.SUCCESS

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.on_inactive()  # while its publishers can still say so (a stop)
        super().on_deactivate(state)
        self.state_label = "inactive"
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._destroy_built()
        self.state_label = "unconfigured"
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        if self.active:
            self.on_inactive()
            super().on_deactivate(state)
        self.state_label = "finalized"
        return TransitionCallbackReturn.SUCCESS

    def _destroy_owned(self) -> None:
        while self._owned:
            self._owned.pop().destroy()

    def destroy_node(self) -> None:
        self._destroy_owned()
        super().destroy_node()

    def start(self) -> None:
        """`autostart`: configure and activate now; raises the reason configure failed."""
        self.trigger_configure()
        if self.configure_error is not None:
            raise self.configure_error
        self.trigger_activate()

    def _lifecycle_status(self) -> tuple[bytes, str, dict[str, object]]:
        level = OK if self.active else WARN
        why = "" if self.active else f"{self.state_label}: not acting"
        if self.configure_error is not None and not self.active:
            why = f"configure failed: {self.configure_error}"
        return level, why, {"lifecycle_state": self.state_label}
