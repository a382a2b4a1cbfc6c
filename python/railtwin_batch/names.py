"""Names of the railtwin FMU's variables (the variable table in ``fmu/src/variables.rs``;
``modelDescription/modelDescription.xml`` is generated from it). The FMU's indexed names count
from 1 (wheelsets from the front, fasteners from the rail start, sensors). The functions for
fasteners and sensors take the 0-based index this package uses (``TrackGrid``'s fastener
index, the sensor's position in a list) and return the FMU's name: fastener index ``i`` is
``fastener_gamma[i + 1]``. Before railtwin 0.2.0 those names counted from 0."""

SPEED = "run.speed_kmh"
X_FRONT_START = "run.x_front_start_m"
DT = "run.dt_s"
ELEMENTS_PER_SPACING = "track.elements_per_spacing"
X_START = "track.x_start_m"
X_END = "track.x_end_m"
FIRST_FASTENER = "track.first_fastener_x_m"
SPACING = "track.fastener_spacing_m"
X_FRONT = "x_front_m"
CARBODY_ACC = "carbody_acceleration_m_s2"
RAIL_PROFILE_FILE = "rail_profile_file"


def fastener_gamma(i: int) -> str:
    """Invalidation factor of fastener ``i`` (0-based) from the rail start: ``fastener_gamma[i + 1]``."""
    return f"fastener_gamma[{i + 1}]"


def fastener_stiffness_factor(i: int) -> str:
    """Stiffness factor of fastener ``i`` (0-based) from the rail start (k = factor (1 - gamma) kf):
    ``fastener_stiffness_factor[i + 1]``."""
    return f"fastener_stiffness_factor[{i + 1}]"


def sensor_x(i: int) -> str:
    """Position of rail sensor ``i`` (0-based), m: ``sensor_x_m[i + 1]``."""
    return f"sensor_x_m[{i + 1}]"


def sensor_displacement(i: int) -> str:
    """Rail displacement at sensor ``i`` (0-based), m (downward positive):
    ``sensor_rail_displacement_m[i + 1]``."""
    return f"sensor_rail_displacement_m[{i + 1}]"


def contact_force(j: int) -> str:
    """Contact force of wheelset j (1 = leading), N."""
    return f"contact_force_n[{j}]"


def rail_under_wheel(j: int) -> str:
    """Rail displacement under wheelset j, m."""
    return f"rail_displacement_under_wheel_m[{j}]"
