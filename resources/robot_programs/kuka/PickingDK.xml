<?xml version="1.0" encoding="UTF-8"?>
<!--
  PickingDK robot link: EthernetKRL (KUKA.EthernetKRL 2.x / 3.x) channel of pickingdk_stream.src.
  Follows robot link protocol version 1 (docs/devices.md). NOT RUN ON A REAL CONTROLLER: a
  reference to start from; check it in KUKA.OfficeLite first.

  Copy to C:\KRC\ROBOTER\Config\User\Common\EthernetKRL\PickingDK.xml on the controller.
  The controller listens (the external system, PickingDK, is the client): set <IP> to the
  controller's address on the PickingDK network and <PORT> to SocketRobotControl's "port".
  EthernetKRL cuts a raw byte stream into fixed records, so every message must be a multiple of
  16 bytes: set SocketRobotControl's "pad_to_16": true. The program pads what it sends the same
  way, in 16-byte records.
  $FLAG[1] is true while the link is up (an interrupt halts the robot when it falls), $FLAG[2]
  rises when a record arrives.
-->
<ETHERNETKRL>
  <CONFIGURATION>
    <EXTERNAL>
      <TYPE>Client</TYPE>
    </EXTERNAL>
    <INTERNAL>
      <ENVIRONMENT>Program</ENVIRONMENT>
      <BUFFERING Mode="FIFO" Limit="4096"/>
      <BUFFSIZE Limit="65534"/>
      <ALIVE Set_Flag="1"/>
      <IP>192.168.1.147</IP>
      <PORT>30010</PORT>
      <PROTOCOL>TCP</PROTOCOL>
      <MESSAGES Display="error" Logging="warning"/>
    </INTERNAL>
  </CONFIGURATION>
  <RECEIVE>
    <RAW>
      <ELEMENT Tag="In" Type="BYTE" Set_Flag="2" Size="16"/>
    </RAW>
  </RECEIVE>
  <SEND>
    <RAW>
      <ELEMENT Tag="Out" Type="BYTE" Size="16"/>
    </RAW>
  </SEND>
</ETHERNETKRL>
