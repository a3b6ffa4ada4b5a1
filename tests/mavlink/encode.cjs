// Writes MAVLink 2 messages encoded by node-mavlink to a file: an autopilot's
// HEARTBEAT (ArduCopter, GUIDED, armed), ATTITUDE, COMMAND_ACK, STATUSTEXT, a
// SET_POSITION_TARGET_LOCAL_NED and a LOCAL_POSITION_NED, signed when a passphrase is given.
//   node encode.cjs FILE [PASSPHRASE]
'use strict';
const fs = require('fs');
const mav = require('node-mavlink');

const [file, passphrase] = process.argv.slice(2);
const key = passphrase ? mav.MavLinkPacketSignature.key(passphrase) : null;
const protocol = new mav.MavLinkProtocolV2(1, 1, key ? mav.MavLinkProtocolV2.IFLAG_SIGNED : 0);

const heartbeat = new mav.minimal.Heartbeat();
heartbeat.type = 2;        // quadrotor
heartbeat.autopilot = 3;   // ArduPilot
heartbeat.baseMode = 1 | 128;  // custom mode, armed
heartbeat.customMode = 4;  // GUIDED
heartbeat.systemStatus = 4;
heartbeat.mavlinkVersion = 3;

const attitude = new mav.common.Attitude();
attitude.timeBootMs = 123456;
attitude.roll = 0.05;
attitude.pitch = -0.02;
attitude.yaw = 1.5;

const ack = new mav.common.CommandAck();
ack.command = 400;
ack.result = 0;

const text = new mav.common.StatusText();
text.severity = 4;
text.text = 'GUIDED timeout';

const target = new mav.common.SetPositionTargetLocalNed();
target.timeBootMs = 42;
target.targetSystem = 1;
target.targetComponent = 1;
target.coordinateFrame = 9;
target.typeMask = 0x05c7;
target.vx = 1.25;
target.vy = -0.5;
target.vz = 0.25;
target.yawRate = 0.1;

const position = new mav.common.LocalPositionNed();
position.timeBootMs = 777;
position.x = 12.5;
position.y = -3.25;
position.z = -80.5;
position.vx = 0.5;
position.vy = -0.25;
position.vz = 0.125;

const chunks = [];
let seq = 0;
let timestamp = Date.now();
for (const msg of [heartbeat, attitude, ack, text, target, position]) {
  let buffer = protocol.serialize(msg, seq++);
  if (key) buffer = protocol.sign(buffer, 1, key, timestamp++);
  chunks.push(buffer);
}
fs.writeFileSync(file, Buffer.concat(chunks));
