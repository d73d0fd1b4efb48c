"""A scenario's setpoints as the messages published once, latched, before t = 0 (by the runner
in the graph, by the library loop in process); each stamped with the time it takes effect."""
from ..scenario import namespace, topic_name
from .convert import fill_message, message_type, time_msg


def setpoint_messages(world):
    """[(topic, message type, message)] of every vessel's setpoints, in scenario order."""
    out = []
    for i, v in enumerate(world['vessels']):
        for j, sp in enumerate(v['setpoints']):
            path = f'setpoints.{j}' if len(world['vessels']) == 1 else \
                f'vessels.{i}.setpoints.{j}'
            msg_type = message_type(sp['type'])
            msg = fill_message(msg_type(), sp.get('fields') or {}, f'{path}.fields.')
            msg.header.stamp = time_msg(int(round(float(sp.get('t', 0.0)) * 1e9)))
            out.append((topic_name(namespace(v), sp['topic']), msg_type, msg))
    return out
