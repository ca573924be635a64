#!/bin/sh
# A calibrator that dies of a signal after saying why (gyrorig's tests).
echo "segmentation fault ahead" >&2
kill -SEGV $$
