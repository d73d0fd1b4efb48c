"""Header stamps read straight from serialized CDR, without decoding the message."""
import struct

_LE = struct.Struct('<iI')
_BE = struct.Struct('>iI')


def cdr_stamp_ns(data):
    """Time at the start of a CDR payload whose first field is a builtin_interfaces/Time (a
    std_msgs/Header, a rosgraph_msgs/Clock): 4-byte encapsulation header (byte 1 odd = little
    endian), int32 sec, uint32 nanosec. None if too short; negative times clamp to 0."""
    if len(data) < 12:
        return None
    sec, nsec = (_LE if data[1] & 1 else _BE).unpack_from(data, 4)
    return max(0, sec * 1_000_000_000 + nsec)
