"""Reads a candump log with python-can and prints one line per frame:
seconds id ext rtr dlc hexdata.  Exit 77 if python-can is missing."""
import sys

try:
    import can
except ImportError:
    sys.exit(77)

for m in can.CanutilsLogReader(sys.argv[1]):
    print("%.6f %X %d %d %d %s" % (m.timestamp, m.arbitration_id, m.is_extended_id,
                                   m.is_remote_frame, m.dlc, bytes(m.data).hex().upper()))
