"""The world a flight happens in: what is not perfect about it, all in one value.

A World gathers the disturbances of one flight; ``reference.loop.fly(world=...)``
applies them. The default World is calm: still air, exact and immediate state,
immediate commands, healthy motors; a calm flight runs exactly the code (and
gives exactly the numbers) of a flight without a World.

    wind           reference.wind.Wind: drag in moving air, turbulence, a gust
    noise          reference.sensors.SensorNoise: noise and bias on what the controller sees
    state_ticks    the controller sees the state this many control ticks old
    command_ticks  a command takes effect this many control ticks after it was given
    speed_cut      reference.faults.RotorSpeedCut: a rotor that cannot reach its top speed
    km_drop        reference.faults.MotorGainDrop: a motor that responds slowly

Model mismatch is not part of the World: the vehicle flown and the parameters
the controller is told are two VehicleParams (``fly(params=...)`` and the
pilot's own ``params``).
"""
from __future__ import annotations

from dataclasses import dataclass

from .faults import MotorGainDrop, RotorSpeedCut
from .sensors import SensorNoise
from .wind import Wind


@dataclass(frozen=True)
class World:
    """The disturbances of one flight (see the module docstring); every one optional."""

    wind: Wind | None = None
    noise: SensorNoise | None = None
    state_ticks: int = 0
    command_ticks: int = 0
    speed_cut: RotorSpeedCut | None = None
    km_drop: MotorGainDrop | None = None

    def __post_init__(self):
        for name in ("state_ticks", "command_ticks"):
            value = getattr(self, name)
            if not (isinstance(value, int) and value >= 0):
                raise ValueError(f"World.{name} must be a whole number of control ticks from 0, got {value!r}")

    @property
    def acts_on_vehicle(self) -> bool:
        """Whether the plant differs from the plain dynamics (wind, late commands, faults)."""
        return (self.wind is not None or self.command_ticks > 0 or self.speed_cut is not None
                or self.km_drop is not None)

    @property
    def acts_on_sensing(self) -> bool:
        """Whether the controller sees something other than the exact, current state."""
        return self.noise is not None or self.state_ticks > 0

    @property
    def calm(self) -> bool:
        return not (self.acts_on_vehicle or self.acts_on_sensing)


CALM = World()
