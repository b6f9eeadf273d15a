<?xml version='1.0' encoding='UTF-8'?>
<gestures version="1" duration="0.0400">
  <text></text>
  <words/>
</gestures>
