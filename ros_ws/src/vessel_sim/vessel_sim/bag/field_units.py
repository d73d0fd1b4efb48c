"""Units of message fields, for plot labels: read from the `[unit]` comments of the message
definitions stored in the bag (vessel_msgs write them on each field or on the comment line
above a group of fields), with a table for the standard messages, which rarely say."""
import re

from .msgdefs import SEPARATOR, PRIMITIVES

UNIT = re.compile(r'\[([^\],]*[A-Za-z/%-][^\],]*)\]')
# path suffix -> unit, for standard messages (REP-103 SI units)
STANDARD = [
    (r'(^|\.)position\.[xyz]$', 'm'), (r'(^|\.)orientation\.[xyzw]$', '-'),
    (r'(^|\.)angular_velocity\.[xyz]$', 'rad/s'), (r'(^|\.)linear_acceleration\.[xyz]$', 'm/s²'),
    (r'(^|\.)linear\.[xyz]$', 'm/s'), (r'(^|\.)angular\.[xyz]$', 'rad/s'),
    (r'(^|\.)force\.[xyz]$', 'N'), (r'(^|\.)torque\.[xyz]$', 'N m'),
    (r'^fluid_pressure$', 'Pa'), (r'^(range|min_range|max_range)$', 'm'),
    (r'^field_of_view$', 'rad'), (r'(^|\.)(sec)$', 's'), (r'(^|\.)nanosec$', 'ns'),
]


def _fields_by_type(text, root_type):
    """{type: [(field, field type, unit)]} from a ros2msg text with its MSG: blocks."""
    blocks = text.split('\n' + SEPARATOR + '\n')
    out = {}
    for i, block in enumerate(blocks):
        if i == 0:
            name, body = root_type, block
        else:
            head, _, body = block.partition('\n')
            name = head[5:].strip() if head.startswith('MSG: ') else head
        pkg = name.split('/')[0]
        # a unit in the file's leading comment ("# Control surface angles [rad]: ...") is the
        # default of its float fields; one on a comment line above a group applies to the group
        fields, block_unit, type_unit, leading = [], None, None, True
        for line in body.splitlines():
            code, _, comment = line.partition('#')
            if not code.strip():
                block_unit = None if not line.strip() else (_unit(comment) or block_unit)
                if leading and block_unit:
                    type_unit = type_unit or block_unit
                continue
            leading = False
            words = code.split()
            if len(words) < 2 or '=' in code:
                continue
            ftype = re.sub(r'\[.*\]$', '', words[0])
            if ftype not in PRIMITIVES and '/' not in ftype:
                ftype = f'{pkg}/{ftype}'
            unit = _unit(comment) or block_unit
            if unit is None and ftype in ('float32', 'float64'):
                unit = type_unit
            fields.append((words[1], ftype, unit))
        out[_short(name)] = fields
    return out


def _unit(comment):
    m = UNIT.search(comment or '')
    return m.group(1).strip() if m else None


def _short(type_name):
    parts = type_name.split('/')
    return f'{parts[0]}/{parts[-1]}'


def field_units(text, root_type):
    """{field path without array indices ('pose.pose.position.x', 'thruster_thrust'): unit}."""
    types = _fields_by_type(text, root_type) if text else {}
    out = {}

    def walk(type_name, prefix, depth, inherited):
        for name, ftype, unit in types.get(_short(type_name), []):
            path = prefix + name
            if ftype in PRIMITIVES:
                if unit or (inherited and ftype in ('float32', 'float64')):
                    out[path] = unit or inherited
            elif depth < 10 and ftype not in ('std_msgs/Header', 'builtin_interfaces/Time'):
                walk(ftype, path + '.', depth + 1, unit or inherited)
    walk(root_type, '', 0, None)
    return out


def unit_of(units, key):
    """Unit of a flattened series key ('thrust.2', 'status.0.level'); '' if unknown."""
    path = '.'.join(p for p in key.split('.') if not p.isdigit())
    if path in units:
        return units[path]
    for pattern, unit in STANDARD:
        if re.search(pattern, path):
            return unit
    return ''
