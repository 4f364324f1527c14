"""Unit conversion constants: multiply a value in the named unit by the constant to get SI.

Example: ``mass = weight_lb * units.LB`` gives kg; ``speed_kt = speed / units.KT`` goes back.
SI is used everywhere inside mjroll; these constants are used only at the edges (YAML, CLI,
reports), always next to a name carrying the unit suffix.
"""

__all__ = ["FT", "IN", "KT", "FPM", "LB", "G0", "LBF", "SLUG", "SLUG_FT2", "HP", "DEG", "RPM",
           "ZERO_CELSIUS"]

FT = 0.3048                      # [m / ft]
IN = 0.0254                      # [m / in]
KT = 1852.0 / 3600.0             # [m/s / kt]
FPM = FT / 60.0                  # [m/s / (ft/min)]
LB = 0.45359237                  # [kg / lb]  (pound mass)
G0 = 9.80665                     # [m/s^2] standard gravity
LBF = LB * G0                    # [N / lbf]
SLUG = LBF / FT                  # [kg / slug]
SLUG_FT2 = SLUG * FT * FT        # [kg m^2 / (slug ft^2)]
HP = 745.69987158227022          # [W / shp]  (mechanical horsepower, 550 ft lbf/s)
DEG = 0.017453292519943295       # [rad / deg]
RPM = 0.10471975511965977        # [rad/s / rpm]
ZERO_CELSIUS = 273.15            # [K] at 0 degC
