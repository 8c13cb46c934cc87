"""Numbers for people: significant figures, units, HTML escaping."""
import html
import math


def sig(v, digits=3):
    """v with `digits` significant figures: 10.7, 0.0172, 1.25e-05 -> 1.25×10⁻⁵,
    integers as integers; booleans as yes/no; None as an en dash."""
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "nan" if math.isnan(v) else ("∞" if v > 0 else "−∞")
    if float(f"{v:.12g}").is_integer() and abs(v) < 1e6:  # 25, and -10.000000000000002 from a grid
        return str(int(round(v))).replace("-", "−")
    if v == 0:
        return "0"
    e = math.floor(math.log10(abs(v)))
    if e < -3 or e >= 6:
        mant = f"{v / 10 ** e:.{digits - 1}f}"
        sup = str(e).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))
        return f"{mant}×10{sup}".replace("-", "−")
    decimals = max(0, digits - 1 - e)
    return f"{v:.{decimals}f}".replace("-", "−")


def plain(v):
    """A set value (a swept parameter) as written: up to 6 significant figures, no trailing zeros."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return sig(v)
    return f"{v:.6g}".replace("-", "−")


def with_unit(v, unit, digits=3):
    s = sig(v, digits)
    if v is None or not unit or unit in ("1", "-", "bool"):
        return s
    return f"{s} {unit}" if unit != "%" else f"{s} %"


def esc(s):
    return html.escape(str(s), quote=True)
