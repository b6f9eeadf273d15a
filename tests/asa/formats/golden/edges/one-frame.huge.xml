<?xml version='1.0' encoding='UTF-8'?>
<gestures version="1" duration="0.0400">
  <text>Hi.</text>
  <words>
    <word text="Hi" start="0.0000" end="0.0400" char-start="0" char-end="2"/>
  </words>
  <gesture type="nod" direction="up-down" amplitude="3.000" start="0.0000" end="0.0400" peak="0.0200"/>
</gestures>
