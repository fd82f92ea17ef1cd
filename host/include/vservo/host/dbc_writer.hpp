// The DBC file of the message catalogue (Vector's CAN database format, read by cantools, SavvyCAN,
// Wireshark's and CANalyzer's decoders): nodes, messages, signals with factor, offset, range and
// unit, multiplexing, comments, the GenMsgCycleTime of periodic messages and value tables of the
// enumerations. docs/vservo.dbc is this function's output; a test keeps the two equal.
#pragma once

#include <string>

namespace vservo {

std::string catalogue_dbc();

// docs/protocol.md's bus-load table: worst-case load at 1 Mbit/s per mode and rate, in Markdown.
std::string bus_load_table();

// docs/protocol.md's message tables, in Markdown.
std::string catalogue_markdown();

// A candump log with one sample of every message, each frame preceded by a comment line listing
// the physical values of its signals: the material for checking the DBC independently of vservo's
// own decoder.
std::string example_log();

}  // namespace vservo
