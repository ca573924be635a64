#!/bin/sh
# A calibrator that never finishes, with a child of its own whose pid it reports (gyrorig's
# tests: the time limit must kill the whole process group, the child too).
sleep 1000 &
echo "thinking forever; child $!" >&2
sleep 1000
