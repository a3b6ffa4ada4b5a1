// Decodes a file of MAVLink bytes with node-mavlink and prints one JSON line per
// packet (message id, header, signature check, fields), then the splitter's counts.
//   node decode.cjs FILE [PASSPHRASE]
'use strict';
const fs = require('fs');
const { Readable } = require('stream');
const mav = require('node-mavlink');

const [file, passphrase] = process.argv.slice(2);
const key = passphrase ? mav.MavLinkPacketSignature.key(passphrase) : null;
const registry = { ...mav.minimal.REGISTRY, ...mav.common.REGISTRY, ...mav.ardupilotmega.REGISTRY };
const splitter = new mav.MavLinkPacketSplitter();
const reader = Readable.from([fs.readFileSync(file)]).pipe(splitter).pipe(new mav.MavLinkPacketParser());

reader.on('data', (packet) => {
  const clazz = registry[packet.header.msgid];
  const fields = {};
  if (clazz) {
    const data = packet.protocol.data(packet.payload, clazz);
    for (const f of clazz.FIELDS) fields[f.source] = data[f.name];
  }
  console.log(JSON.stringify({
    msgid: packet.header.msgid,
    name: clazz ? clazz.MSG_NAME : null,
    seq: packet.header.seq,
    sysid: packet.header.sysid,
    compid: packet.header.compid,
    incompat: packet.header.incompatibilityFlags,
    signed: packet.signature !== null,
    signature_ok: packet.signature && key ? packet.signature.matches(key) : null,
    link_id: packet.signature ? packet.signature.linkId : null,
    timestamp: packet.signature ? packet.signature.timestamp : null,
    fields,
  }));
});
reader.on('end', () => {
  console.log(JSON.stringify({
    summary: true,
    valid: splitter.validPackages,
    invalid: splitter.invalidPackages,
    unknown: splitter.unknownPackagesCount,
  }));
});
