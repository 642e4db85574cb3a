// Reads an MCAP file with the official reader (@mcap/core) and checks it against what the
// C++ test expects: node mcap_check.mjs FILE.mcap EXPECT.json. Exit 0 when every check holds;
// otherwise each failed check is printed and the exit code is 1.
//
// EXPECT.json: { "channels": { "<topic>": { "schema": "foxglove.Log", "count": 3 }, ... },
//                "start": "<ns>", "end": "<ns>", "seek": "<ns>", "after_seek": <messages at or after seek>,
//                "min_chunks": <n>, "truncate_at": <0..1> }
// A channel's "count" may be null: the channel must be there, with any number of messages.
// Without "after_seek", a seek must return exactly the messages the full read has at or
// after "seek". With "truncate_at", the file cut to that fraction of its size (what a killed
// recorder leaves) is read front to back: every chunk wholly before the cut must come back.
// The output's last line is JSON: the counts per channel, the time range and the chunks.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { open, readFile } from "node:fs/promises";
import { crc32 } from "node:zlib";

const [file, expectFile] = process.argv.slice(2);
const expect = JSON.parse(await readFile(expectFile, "utf8"));
const failures = [];
const check = (ok, what) => {
  if (!ok) failures.push(what);
};

const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buf = new Uint8Array(Number(size));
    await handle.read(buf, 0, Number(size), Number(offset));
    return buf;
  },
};

// The summary: channels with their schemas, statistics, the chunk index (and its CRC, checked
// by Initialize).
const reader = await McapIndexedReader.Initialize({ readable });
const topics = Object.keys(expect.channels);
check(reader.channelsById.size === topics.length, `${reader.channelsById.size} channels, expected ${topics.length}`);
const topicOf = new Map();
for (const channel of reader.channelsById.values()) {
  topicOf.set(channel.id, channel.topic);
  const want = expect.channels[channel.topic];
  check(want !== undefined, `unexpected channel ${channel.topic}`);
  check(channel.messageEncoding === "json", `${channel.topic}: message encoding ${channel.messageEncoding}`);
  const schema = reader.schemasById.get(channel.schemaId);
  check(schema !== undefined, `${channel.topic}: no schema ${channel.schemaId}`);
  if (!schema || !want) continue;
  check(schema.name === want.schema, `${channel.topic}: schema ${schema.name}, expected ${want.schema}`);
  check(schema.encoding === "jsonschema", `${channel.topic}: schema encoding ${schema.encoding}`);
  try {
    const s = JSON.parse(new TextDecoder().decode(schema.data));
    check(s.type === "object" && typeof s.properties === "object", `${channel.topic}: schema is not an object schema`);
  } catch (e) {
    check(false, `${channel.topic}: schema is not JSON (${e.message})`);
  }
}
const stats = reader.statistics;
check(stats !== undefined, "no statistics record");
const total = topics.reduce((n, t) => n + (expect.channels[t].count ?? 0), 0);
const anyCount = topics.some((t) => expect.channels[t].count === null);
if (stats) {
  if (!anyCount) check(stats.messageCount === BigInt(total), `statistics: ${stats.messageCount} messages, expected ${total}`);
  if (expect.start !== undefined)
    check(stats.messageStartTime === BigInt(expect.start), `statistics: start ${stats.messageStartTime}, expected ${expect.start}`);
  if (expect.end !== undefined)
    check(stats.messageEndTime === BigInt(expect.end), `statistics: end ${stats.messageEndTime}, expected ${expect.end}`);
  for (const [id, n] of stats.channelMessageCounts) {
    const t = topicOf.get(id);
    check(t && (expect.channels[t].count === null || n === BigInt(expect.channels[t].count)), `statistics: ${t} has ${n} messages`);
  }
}
check(reader.chunkIndexes.length >= expect.min_chunks, `${reader.chunkIndexes.length} chunks, expected at least ${expect.min_chunks}`);

// Every message through the index, in log-time order, each a JSON object.
const counts = {};
let last = -1n;
const times = [];
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const t = topicOf.get(m.channelId);
  counts[t] = (counts[t] ?? 0) + 1;
  times.push(m.logTime);
  check(m.logTime >= last, `${t}: message at ${m.logTime} after one at ${last}`);
  last = m.logTime;
  try {
    const j = JSON.parse(new TextDecoder().decode(m.data));
    check(typeof j === "object" && j !== null, `${t}: a message is not a JSON object`);
  } catch (e) {
    check(false, `${t}: a message is not JSON (${e.message})`);
  }
}
for (const t of topics)
  if (expect.channels[t].count !== null)
    check((counts[t] ?? 0) === expect.channels[t].count, `${t}: ${counts[t] ?? 0} messages, expected ${expect.channels[t].count}`);
const read = times.length;
if (stats) check(stats.messageCount === BigInt(read), `statistics: ${stats.messageCount} messages, the index gave ${read}`);

// Seeking: only what is at or after the time comes back.
let after = 0;
for await (const m of reader.readMessages({ startTime: BigInt(expect.seek) })) {
  check(m.logTime >= BigInt(expect.seek), `seek: a message at ${m.logTime} before ${expect.seek}`);
  ++after;
}
const wantAfter = expect.after_seek ?? times.filter((t) => t >= BigInt(expect.seek)).length;
check(after === wantAfter, `seek to ${expect.seek}: ${after} messages, expected ${wantAfter}`);

// The data section's CRC, and a plain front-to-back read (chunk CRCs checked) to the footer.
const bytes = await readFile(file);
if (reader.dataSectionCrc !== undefined)
  check(crc32(bytes.subarray(0, Number(reader.dataEndOffset))) === reader.dataSectionCrc, "data section CRC differs");
else check(false, "no data section CRC");
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let streamed = 0, footer = false;
for (let r; (r = stream.nextRecord()); ) {
  if (r.type === "Message") ++streamed;
  if (r.type === "Footer") footer = true;
}
check(stream.done() && footer, "the stream reader did not reach the footer");
check(streamed === read, `stream reader: ${streamed} messages, expected ${read}`);

// A file cut short: the stream reader gives every message of the chunks wholly before the
// cut (their message index records say how many) and then waits for more bytes; the indexed
// reader refuses the file (no footer).
let truncated;
if (expect.truncate_at !== undefined) {
  const cut = Math.floor(bytes.length * expect.truncate_at);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let wholeChunks = 0, wholeMessages = 0;
  for (const ci of reader.chunkIndexes) {
    if (ci.chunkStartOffset + ci.chunkLength > BigInt(cut)) continue;
    ++wholeChunks;
    for (const off of ci.messageIndexOffsets.values()) {
      // Message Index: opcode, u64 length, u16 channel, u32 byte length of 16-byte entries.
      wholeMessages += view.getUint32(Number(off) + 1 + 8 + 2, true) / 16;
    }
  }
  const part = new McapStreamReader({ validateCrcs: true });
  part.append(bytes.subarray(0, cut));
  let got = 0, error = "";
  try {
    for (let r; (r = part.nextRecord()); ) if (r.type === "Message") ++got;
  } catch (e) {
    error = e.message;
  }
  check(error === "", `cut at ${cut} bytes: the stream reader failed: ${error}`);
  check(!part.done(), `cut at ${cut} bytes: the stream reader says the file is complete`);
  check(wholeChunks >= 1, `cut at ${cut} bytes: no whole chunk before the cut`);
  check(got === wholeMessages, `cut at ${cut} bytes: ${got} messages read, the ${wholeChunks} whole chunks hold ${wholeMessages}`);
  let indexed = "opened";
  try {
    const cutHandle = { size: async () => BigInt(cut), read: async (o, n) => bytes.subarray(Number(o), Number(o) + Number(n)) };
    await McapIndexedReader.Initialize({ readable: cutHandle });
  } catch (e) {
    indexed = `refused (${e.message})`;
  }
  truncated = { cut, whole_chunks: wholeChunks, messages: got, indexed_reader: indexed };
}

await handle.close();
if (failures.length > 0) {
  for (const f of failures) console.error(`mcap_check: ${f}`);
  process.exit(1);
}
console.log(`mcap_check: ${file} OK: ${topics.length} channels, ${read} messages, ${reader.chunkIndexes.length} chunks`);
console.log(
  JSON.stringify({
    counts,
    start: stats ? String(stats.messageStartTime) : null,
    end: stats ? String(stats.messageEndTime) : null,
    chunks: reader.chunkIndexes.length,
    truncated,
  }),
);
