// The message catalogue: every CAN message of vservo, defined once. The DBC file (docs/vservo.dbc,
// printed by `vs-dbc`), docs/protocol.md and both ends of the bus derive from these tables.
//
// Conventions of every message (docs/protocol.md, "Frame layout"):
//  - byte 0: …CRC, CRC-8 SAE J1850 over the data ID and bytes 1..n-1 (e2e_protection.hpp);
//  - byte 1, bits 0-3: …Counter, the alive counter of the sample;
//  - byte 1, bits 4-7: …Frame, the multiplexor of multi-frame messages (free in single frames);
//  - bytes 2-7: the signals, little-endian (Intel), fixed point;
//  - what the controller acts on (commands, settings, references, measurements) and what an arm on
//    the bus acts on (the commanded camera velocity) is authenticated:
//    its last frame is the authenticator, freshness (bytes 2-3) and truncated AES-128-CMAC
//    (bytes 4-7) of the whole sample (sample_authentication.hpp).
// Identifiers order priorities: commands and state first, then measurements, then telemetry and
// set-points. Periods are those of a 100 Hz control loop (the rate is a configuration: 50-200 Hz).
#pragma once

#include <cstddef>
#include <cstdint>

#include "vservo/protocol/can_frame.hpp"
#include "vservo/protocol/message_spec.hpp"
#include "vservo/protocol/wire_enums.hpp"

namespace vservo::protocol {

inline constexpr std::uint16_t kControlPeriodMs = 10;
// Joint telemetry follows the control steps but, free-running, at most every 20 ms: a display or a
// simulated camera needs no more, and at 100 Hz the bus then keeps the moment servo under 30 %
// (docs/protocol.md, "Bus load"). In lockstep it answers every step.
inline constexpr std::uint16_t kJointTelemetryPeriodMs = 20;

// --- ControllerCommand (host → controller, on event) ------------------------------------------
enum CommandSignal : int { kCommandCrc, kCommandCounter, kCommandFrame, kCommandCode, kCommandFreshness, kCommandMac };
inline constexpr SignalSpec kCommandSignals[] = {
    crc_signal("CommandCRC"),
    counter_signal("CommandCounter"),
    multiplexor_signal("CommandFrame"),
    enum_signal("CommandCode", 16, 8, kMaxCommandCode, "1 enable, 2 disable, 3 stop, 4 clear fault", 0),
    freshness_signal("CommandFreshness", 1),
    mac_signal("CommandMAC", 1),
};

// --- SessionRequest (host → controller) and SessionAnnounce (controller → host) ------------------
// The freshness handshake (docs/protocol.md, "Authentication"): a host asks for a new session with a
// random nonce; the controller draws a new session value and announces it with the nonce echoed,
// at once and then every second. 32-bit values travel as two 16-bit halves, which every scalar
// the controller may run on (float among them) holds exactly.
enum SessionRequestSignal : int {
  kRequestCrc,
  kRequestCounter,
  kRequestFrame,
  kRequestNonceLow,
  kRequestNonceHigh,
  kRequestFreshness,
  kRequestMac
};
inline constexpr SignalSpec kSessionRequestSignals[] = {
    crc_signal("RequestCRC"),
    counter_signal("RequestCounter"),
    multiplexor_signal("RequestFrame"),
    unsigned_signal("RequestNonceLow", 16, 16, 1.0, "", "host's random nonce, bits 0-15", 0),
    unsigned_signal("RequestNonceHigh", 32, 16, 1.0, "", "host's random nonce, bits 16-31", 0),
    freshness_signal("RequestFreshness", 1),
    mac_signal("RequestMAC", 1),
};
enum SessionAnnounceSignal : int {
  kAnnounceCrc,
  kAnnounceCounter,
  kAnnounceFrame,
  kAnnounceSessionLow,
  kAnnounceSessionHigh,
  kAnnounceNonceLow,
  kAnnounceNonceHigh,
  kAnnounceFreshness,
  kAnnounceMac
};
inline constexpr SignalSpec kSessionAnnounceSignals[] = {
    crc_signal("AnnounceCRC"),
    counter_signal("AnnounceCounter"),
    multiplexor_signal("AnnounceFrame"),
    unsigned_signal("SessionLow", 16, 16, 1.0, "", "controller's session value, bits 0-15", 0),
    unsigned_signal("SessionHigh", 32, 16, 1.0, "", "controller's session value, bits 16-31", 0),
    unsigned_signal("EchoedNonceLow", 16, 16, 1.0, "", "nonce of the request that started the session, bits 0-15", 1),
    unsigned_signal("EchoedNonceHigh", 32, 16, 1.0, "", "nonce of the request, bits 16-31 (0: started at boot)", 1),
    freshness_signal("AnnounceFreshness", 2),
    mac_signal("AnnounceMAC", 2),
};

// --- ArmJoinRequest (arm → controller) and ArmJoinAnnounce (controller → arm) -------------------
// How an arm node on the bus learns where the controller's CameraVelocity stream is, without
// changing the session: it asks with a random nonce; the controller answers with its session, the
// freshness value of its next CameraVelocity sample and the nonce echoed, MAC'd with the key. An
// arm that joins mid-session therefore takes no sample made before it asked (a replay), and an
// old answer echoes another nonce.
enum ArmJoinRequestSignal : int {
  kJoinRequestCrc,
  kJoinRequestCounter,
  kJoinRequestFrame,
  kJoinRequestNonceLow,
  kJoinRequestNonceHigh,
  kJoinRequestFreshness,
  kJoinRequestMac
};
inline constexpr SignalSpec kArmJoinRequestSignals[] = {
    crc_signal("JoinRequestCRC"),
    counter_signal("JoinRequestCounter"),
    multiplexor_signal("JoinRequestFrame"),
    unsigned_signal("JoinNonceLow", 16, 16, 1.0, "", "arm's random nonce, bits 0-15", 0),
    unsigned_signal("JoinNonceHigh", 32, 16, 1.0, "", "arm's random nonce, bits 16-31", 0),
    freshness_signal("JoinRequestFreshness", 1),
    mac_signal("JoinRequestMAC", 1),
};
enum ArmJoinAnnounceSignal : int {
  kJoinAnnounceCrc,
  kJoinAnnounceCounter,
  kJoinAnnounceFrame,
  kJoinSessionLow,
  kJoinSessionHigh,
  kJoinVelocityFreshnessLow,
  kJoinVelocityFreshnessHigh,
  kJoinEchoedNonceLow,
  kJoinEchoedNonceHigh,
  kJoinAnnounceFreshness,
  kJoinAnnounceMac
};
inline constexpr SignalSpec kArmJoinAnnounceSignals[] = {
    crc_signal("JoinAnnounceCRC"),
    counter_signal("JoinAnnounceCounter"),
    multiplexor_signal("JoinAnnounceFrame"),
    unsigned_signal("JoinSessionLow", 16, 16, 1.0, "", "controller's session value, bits 0-15", 0),
    unsigned_signal("JoinSessionHigh", 32, 16, 1.0, "", "controller's session value, bits 16-31", 0),
    unsigned_signal("NextVelocityFreshnessLow", 48, 16, 1.0, "",
                    "freshness value of the next CameraVelocity sample, bits 0-15", 0),
    unsigned_signal("NextVelocityFreshnessHigh", 16, 16, 1.0, "", "the same value, bits 16-31", 1),
    unsigned_signal("JoinEchoedNonceLow", 32, 16, 1.0, "", "nonce of the arm's request, bits 0-15", 1),
    unsigned_signal("JoinEchoedNonceHigh", 48, 16, 1.0, "", "nonce of the arm's request, bits 16-31", 1),
    freshness_signal("JoinAnnounceFreshness", 2),
    mac_signal("JoinAnnounceMAC", 2),
};

// --- ControllerHeartbeat (controller → host, 50 ms and on every state change) -------------------
enum HeartbeatSignal : int {
  kHeartbeatCrc,
  kHeartbeatCounter,
  kHeartbeatState,
  kHeartbeatMode,
  kHeartbeatFault,
  kHeartbeatSteps,
  kHeartbeatErrorNorm
};
inline constexpr SignalSpec kHeartbeatSignals[] = {
    crc_signal("HeartbeatCRC"),
    counter_signal("HeartbeatCounter"),
    enum_signal("SupervisorState", 16, 4, kMaxSupervisorState, "0 idle, 1 servoing, 2 converged, 3 fault"),
    enum_signal("ServoMode", 20, 4, kMaxServoMode, "0 none, 1 moments, 2 pose"),
    enum_signal("FaultCode", 24, 8, kMaxFaultCode, "first cause of the latched fault, 0 none"),
    unsigned_signal("StepCount", 32, 16, 1.0, "", "control steps since start, modulo 65536"),
    unsigned_signal("ErrorNorm", 48, 16, 1e-4, "", "|s - s*| of the last step"),
};

// --- MomentSample (tracker → controller, every image) and DesiredMoments (host, on event) --------
// The 28 moments m_ij, i + j <= 6, shape-normalised so that fixed point keeps their precision
// (docs/protocol.md, "Moment encoding"): m00, the centroid (xg, yg), the spread r² = (μ20 + μ02)/m00
// and η_ij = μ_ij / (m00 r^(i+j)), the scale-free centred moments (η20 + η02 = 1, so η02 is implied).
// Ranges ±2 (orders 2, 3), ±4 (orders 4, 5), ±8 (order 6) hold any compact object: a 20:1 bar has
// η40 = 1.8 and η60 = 3.9; an object beyond them (far-apart blobs, outlier points) is refused.
enum MomentSignal : int {
  kMomentCrc,
  kMomentCounter,
  kMomentFrame,
  kMomentKind,
  kMomentM00,
  kMomentXg,
  kMomentYg,
  kMomentSpread,
  kMomentEta20,
  kMomentEta11,
  kMomentEta30,
  kMomentFirstHigherEta  // then η21 … η06 in moment_index order
};
inline constexpr int kMomentFrames = 16;  // 15 of moments, the authenticator
inline constexpr SignalSpec kMomentSignals[] = {
    crc_signal("MomentCRC"),
    counter_signal("MomentCounter"),
    multiplexor_signal("MomentFrame"),
    enum_signal("MomentKind", 16, 1, 1, "0 dense region, 1 discrete points", 0),
    unsigned_signal("MomentM00", 24, 40, 0x1p-28, "", "m00: area in normalised units, or the number of points", 0),
    signed_signal("MomentXg", 16, 24, 0x1p-20, "", "centroid x, normalised image coordinates", 1),
    signed_signal("MomentYg", 40, 24, 0x1p-20, "", "centroid y, normalised image coordinates", 1),
    unsigned_signal("MomentSpread", 16, 32, 0x1p-32, "", "r2 = (mu20 + mu02) / m00", 2),
    signed_signal("MomentEta20", 40, 24, 0x1p-22, "", "normalised centred moment, order 2", 14),
    signed_signal("MomentEta11", 16, 24, 0x1p-22, "", "normalised centred moment, order 2", 3),
    signed_signal("MomentEta30", 40, 24, 0x1p-22, "", "normalised centred moment, order 3", 3),
    signed_signal("MomentEta21", 16, 24, 0x1p-22, "", "normalised centred moment, order 3", 4),
    signed_signal("MomentEta12", 40, 24, 0x1p-22, "", "normalised centred moment, order 3", 4),
    signed_signal("MomentEta03", 16, 24, 0x1p-22, "", "normalised centred moment, order 3", 5),
    signed_signal("MomentEta40", 40, 24, 0x1p-21, "", "normalised centred moment, order 4", 5),
    signed_signal("MomentEta31", 16, 24, 0x1p-21, "", "normalised centred moment, order 4", 6),
    signed_signal("MomentEta22", 40, 24, 0x1p-21, "", "normalised centred moment, order 4", 6),
    signed_signal("MomentEta13", 16, 24, 0x1p-21, "", "normalised centred moment, order 4", 7),
    signed_signal("MomentEta04", 40, 24, 0x1p-21, "", "normalised centred moment, order 4", 7),
    signed_signal("MomentEta50", 16, 24, 0x1p-21, "", "normalised centred moment, order 5", 8),
    signed_signal("MomentEta41", 40, 24, 0x1p-21, "", "normalised centred moment, order 5", 8),
    signed_signal("MomentEta32", 16, 24, 0x1p-21, "", "normalised centred moment, order 5", 9),
    signed_signal("MomentEta23", 40, 24, 0x1p-21, "", "normalised centred moment, order 5", 9),
    signed_signal("MomentEta14", 16, 24, 0x1p-21, "", "normalised centred moment, order 5", 10),
    signed_signal("MomentEta05", 40, 24, 0x1p-21, "", "normalised centred moment, order 5", 10),
    signed_signal("MomentEta60", 16, 24, 0x1p-20, "", "normalised centred moment, order 6", 11),
    signed_signal("MomentEta51", 40, 24, 0x1p-20, "", "normalised centred moment, order 6", 11),
    signed_signal("MomentEta42", 16, 24, 0x1p-20, "", "normalised centred moment, order 6", 12),
    signed_signal("MomentEta33", 40, 24, 0x1p-20, "", "normalised centred moment, order 6", 12),
    signed_signal("MomentEta24", 16, 24, 0x1p-20, "", "normalised centred moment, order 6", 13),
    signed_signal("MomentEta15", 40, 24, 0x1p-20, "", "normalised centred moment, order 6", 13),
    signed_signal("MomentEta06", 16, 24, 0x1p-20, "", "normalised centred moment, order 6", 14),
    freshness_signal("MomentFreshness", 15),
    mac_signal("MomentMAC", 15),
};

// --- ObjectPose (tracker → controller, every image) and DesiredPose (host, on event) ------------
// cMo, the pose of the object in the camera frame: translation and θu (paper §3, 2½D servo).
enum PoseSignal : int {
  kPoseCrc,
  kPoseCounter,
  kPoseFrame,
  kPoseTx,
  kPoseTy,
  kPoseTz,
  kPoseTux,
  kPoseTuy,
  kPoseTuz,
  kPoseInlierRatio,
  kPoseResidual,
  kPoseSites
};
inline constexpr int kPoseFrames = 5;  // 4 of pose and quality, the authenticator
inline constexpr SignalSpec kPoseSignals[] = {
    crc_signal("PoseCRC"),
    counter_signal("PoseCounter"),
    multiplexor_signal("PoseFrame"),
    signed_signal("PoseTx", 16, 24, 0x1p-20, "m", "translation of cMo", 0),
    signed_signal("PoseTy", 40, 24, 0x1p-20, "m", "translation of cMo", 0),
    signed_signal("PoseTz", 16, 24, 0x1p-20, "m", "translation of cMo", 1),
    signed_signal("PoseTux", 40, 24, 0x1p-21, "rad", "theta-u rotation of cMo", 1),
    signed_signal("PoseTuy", 16, 24, 0x1p-21, "rad", "theta-u rotation of cMo", 2),
    signed_signal("PoseTuz", 40, 24, 0x1p-21, "rad", "theta-u rotation of cMo", 2),
    bounded_signal("PoseInlierRatio", 16, 16, 1e-4, 0.0, 1.0, "", "share of sites with robust weight > 0.5", 3),
    unsigned_signal("PoseResidual", 32, 16, 1e-3, "px", "robust RMS residual", 3),
    unsigned_signal("PoseSites", 48, 16, 1.0, "", "sites used by the estimator", 3),
    freshness_signal("PoseFreshness", 4),
    mac_signal("PoseMAC", 4),
};

// --- TrackingStatus (tracker → controller, 100 ms) ------------------------------------------------
enum TrackingSignal : int {
  kTrackingCrc,
  kTrackingCounter,
  kTrackingFrame,
  kTrackingState,
  kTrackingImages,
  kTrackingTime,
  kTrackingFreshness,
  kTrackingMac
};
inline constexpr SignalSpec kTrackingSignals[] = {
    crc_signal("TrackingCRC"),
    counter_signal("TrackingCounter"),
    multiplexor_signal("TrackingFrame"),
    enum_signal("TrackingState", 16, 4, kMaxTrackingState, "0 initialising, 1 tracking, 2 lost", 0),
    unsigned_signal("ImageCount", 24, 16, 1.0, "", "images processed, modulo 65536", 0),
    unsigned_signal("ProcessingTime", 40, 16, 0.01, "ms", "time from image to measurement sent", 0),
    freshness_signal("TrackingFreshness", 1),
    mac_signal("TrackingMAC", 1),
};

// --- CameraVelocity (controller → arm and host, every step) ---------------------------------------
// The twist an arm on the bus moves by (hal/bus_only's arm), so authenticated like a command: an
// arm node takes it only with the key, in the session and from the freshness value it was given
// when it joined (ArmJoinAnnounce).
enum VelocitySignal : int {
  kVelocityCrc,
  kVelocityCounter,
  kVelocityFrame,
  kVx,
  kVy,
  kVz,
  kWx,
  kWy,
  kWz,
  kVelocityFreshness,
  kVelocityMac
};
inline constexpr SignalSpec kVelocitySignals[] = {
    crc_signal("VelocityCRC"),
    counter_signal("VelocityCounter"),
    multiplexor_signal("VelocityFrame"),
    signed_signal("Vx", 16, 16, 1e-4, "m/s", "commanded camera velocity, camera frame", 0),
    signed_signal("Vy", 32, 16, 1e-4, "m/s", "commanded camera velocity, camera frame", 0),
    signed_signal("Vz", 48, 16, 1e-4, "m/s", "commanded camera velocity, camera frame", 0),
    signed_signal("Wx", 16, 16, 1e-4, "rad/s", "commanded camera velocity, camera frame", 1),
    signed_signal("Wy", 32, 16, 1e-4, "rad/s", "commanded camera velocity, camera frame", 1),
    signed_signal("Wz", 48, 16, 1e-4, "rad/s", "commanded camera velocity, camera frame", 1),
    freshness_signal("VelocityFreshness", 2),
    mac_signal("VelocityMAC", 2),
};

// --- JointPosition (controller → host, every step; free-running at most every 20 ms) ---------------
enum JointPositionSignal : int { kJointPositionCrc, kJointPositionCounter, kJointPositionFrame, kQ1 };
inline constexpr SignalSpec kJointPositionSignals[] = {
    crc_signal("JointPositionCRC"),
    counter_signal("JointPositionCounter"),
    multiplexor_signal("JointPositionFrame"),
    signed_signal("Q1", 16, 24, 0x1p-20, "rad", "joint position", 0),
    signed_signal("Q2", 40, 24, 0x1p-20, "rad", "joint position", 0),
    signed_signal("Q3", 16, 24, 0x1p-20, "rad", "joint position", 1),
    signed_signal("Q4", 40, 24, 0x1p-20, "rad", "joint position", 1),
    signed_signal("Q5", 16, 24, 0x1p-20, "rad", "joint position", 2),
    signed_signal("Q6", 40, 24, 0x1p-20, "rad", "joint position", 2),
};

// --- ArmJointPosition (arm → host, every arm step, at most every 20 ms) ----------------------------
// The joint state of an arm node on the bus (a controller whose arm is bus-only has none to
// publish): what a simulated camera renders at, what a display shows. Telemetry: not authenticated.
enum ArmJointPositionSignal : int { kArmJointPositionCrc, kArmJointPositionCounter, kArmJointPositionFrame, kArmQ1 };
inline constexpr SignalSpec kArmJointPositionSignals[] = {
    crc_signal("ArmJointPositionCRC"),
    counter_signal("ArmJointPositionCounter"),
    multiplexor_signal("ArmJointPositionFrame"),
    signed_signal("ArmQ1", 16, 24, 0x1p-20, "rad", "joint position measured by the arm", 0),
    signed_signal("ArmQ2", 40, 24, 0x1p-20, "rad", "joint position measured by the arm", 0),
    signed_signal("ArmQ3", 16, 24, 0x1p-20, "rad", "joint position measured by the arm", 1),
    signed_signal("ArmQ4", 40, 24, 0x1p-20, "rad", "joint position measured by the arm", 1),
    signed_signal("ArmQ5", 16, 24, 0x1p-20, "rad", "joint position measured by the arm", 2),
    signed_signal("ArmQ6", 40, 24, 0x1p-20, "rad", "joint position measured by the arm", 2),
};

// --- JointVelocity (controller → host, 100 ms) ----------------------------------------------------
enum JointVelocitySignal : int { kJointVelocityCrc, kJointVelocityCounter, kJointVelocityFrame, kQd1 };
inline constexpr SignalSpec kJointVelocitySignals[] = {
    crc_signal("JointVelocityCRC"),
    counter_signal("JointVelocityCounter"),
    multiplexor_signal("JointVelocityFrame"),
    signed_signal("Qd1", 16, 16, 1e-4, "rad/s", "joint velocity", 0),
    signed_signal("Qd2", 32, 16, 1e-4, "rad/s", "joint velocity", 0),
    signed_signal("Qd3", 48, 16, 1e-4, "rad/s", "joint velocity", 0),
    signed_signal("Qd4", 16, 16, 1e-4, "rad/s", "joint velocity", 1),
    signed_signal("Qd5", 32, 16, 1e-4, "rad/s", "joint velocity", 1),
    signed_signal("Qd6", 48, 16, 1e-4, "rad/s", "joint velocity", 1),
};

// --- FaultCounters (controller → host, 1 s) -------------------------------------------------------
enum FaultCounterSignal : int {
  kCountersCrc,
  kCountersCounter,
  kCountersFrame,
  kCrcErrors,
  kCounterRepeats,
  kCounterJumps,
  kWrongLength,
  kUnknownId,
  kPartialSamples,
  kRangeErrors,
  kStaleMeasurements,
  kBusErrors,
  kAuthenticationFailures,
  kSessionsStarted,
  kStandstillViolations
};
inline constexpr SignalSpec kFaultCounterSignals[] = {
    crc_signal("CountersCRC"),
    counter_signal("CountersCounter"),
    multiplexor_signal("CountersFrame"),
    unsigned_signal("CrcErrors", 16, 16, 1.0, "", "frames rejected for a bad CRC (saturates)", 0),
    unsigned_signal("CounterRepeats", 32, 16, 1.0, "", "samples rejected as repeated", 0),
    unsigned_signal("CounterJumps", 48, 16, 1.0, "", "samples rejected for a counter jump", 0),
    unsigned_signal("WrongLength", 16, 16, 1.0, "", "frames rejected for their length", 1),
    unsigned_signal("UnknownId", 32, 16, 1.0, "", "frames with an identifier nobody expects", 1),
    unsigned_signal("PartialSamples", 48, 16, 1.0, "", "multi-frame samples dropped incomplete", 1),
    unsigned_signal("RangeErrors", 16, 16, 1.0, "", "frames with a signal out of range", 2),
    unsigned_signal("StaleMeasurements", 32, 16, 1.0, "", "watchdog expiries", 2),
    unsigned_signal("BusErrors", 48, 16, 1.0, "", "error frames and failed sends", 2),
    unsigned_signal("AuthFailures", 16, 16, 1.0, "", "samples rejected for their authenticator", 3),
    unsigned_signal("SessionsStarted", 32, 16, 1.0, "", "sessions drawn since start, the boot's among them", 3),
    unsigned_signal("StandstillViolations", 48, 16, 1.0, "", "stops after which the arm went on moving", 3),
};

// --- Configuration (host → controller, on event) ----------------------------------------------
enum SelectModeSignal : int {
  kSelectCrc,
  kSelectCounter,
  kSelectFrame,
  kSelectServoMode,
  kSelectSymmetry,
  kSelectInteraction,
  kSelectFirstInvariant,
  kSelectSecondInvariant,
  kSelectFeedForward,
  kSelectMomentLaw,
  kSelectFreshness,
  kSelectMac
};
inline constexpr SignalSpec kSelectModeSignals[] = {
    crc_signal("SelectModeCRC"),
    counter_signal("SelectModeCounter"),
    multiplexor_signal("SelectModeFrame"),
    enum_signal("ServoMode", 16, 4, kMaxServoMode, "1 moments, 2 pose", 0),
    enum_signal("ObjectSymmetry", 20, 1, 1, "0 non-symmetric, 1 centro-symmetric (alpha mod pi)", 0),
    enum_signal("InteractionModel", 24, 2, 2, "0 desired L*, 1 current L, 2 their mean", 0),
    enum_signal("FirstInvariant", 32, 8, 14, "0 automatic selection, 1..10 c1..c10, 11 sx, 12 sy, 13 px, 14 py", 0),
    enum_signal("SecondInvariant", 40, 8, 14, "as FirstInvariant", 0),
    enum_signal("FeedForward", 21, 1, 1, "pose servo: 0 off, 1 compensate the object's motion", 0),
    enum_signal("MomentLaw", 22, 1, 1,
                "moment servo: 0 decoupled features (paper), 1 2.5D on the plane pose from the moments", 0),
    freshness_signal("SelectModeFreshness", 1),
    mac_signal("SelectModeMAC", 1),
};

enum SetGainSignal : int {
  kGainCrc,
  kGainCounter,
  kGainFrame,
  kGainZero,
  kGainInfinity,
  kGainSlope,
  kGainFreshness,
  kGainMac
};
inline constexpr SignalSpec kSetGainSignals[] = {
    crc_signal("SetGainCRC"),
    counter_signal("SetGainCounter"),
    multiplexor_signal("SetGainFrame"),
    unsigned_signal("GainZero", 16, 16, 1e-3, "1/s", "adaptive gain at zero error (lambda(0))", 0),
    unsigned_signal("GainInfinity", 32, 16, 1e-3, "1/s", "adaptive gain at large error", 0),
    unsigned_signal("GainSlope", 48, 16, 1e-2, "", "slope of the gain at zero error; 0 with equal gains: constant", 0),
    freshness_signal("SetGainFreshness", 1),
    mac_signal("SetGainMAC", 1),
};

enum SetLimitsSignal : int {
  kLimitsCrc,
  kLimitsCounter,
  kLimitsFrame,
  kMaxLinearSpeed,
  kMaxAngularSpeed,
  kMaxCondition,
  kLimitsFreshness,
  kLimitsMac
};
inline constexpr SignalSpec kSetLimitsSignals[] = {
    crc_signal("SetLimitsCRC"),
    counter_signal("SetLimitsCounter"),
    multiplexor_signal("SetLimitsFrame"),
    unsigned_signal("MaxLinearSpeed", 16, 16, 1e-4, "m/s", "camera translation speed limit", 0),
    unsigned_signal("MaxAngularSpeed", 32, 16, 1e-4, "rad/s", "camera rotation speed limit", 0),
    unsigned_signal("MaxConditionNumber", 48, 16, 1.0, "", "interaction matrices worse than this are refused", 0),
    freshness_signal("SetLimitsFreshness", 1),
    mac_signal("SetLimitsMAC", 1),
};

enum SetTargetSignal : int {
  kTargetCrc,
  kTargetCounter,
  kTargetFrame,
  kTargetDepth,
  kTargetThreshold,
  kTargetSteps,
  kTargetWatchdog,
  kTargetFreshness,
  kTargetMac
};
inline constexpr SignalSpec kSetTargetSignals[] = {
    crc_signal("SetTargetCRC"),
    counter_signal("SetTargetCounter"),
    multiplexor_signal("SetTargetFrame"),
    unsigned_signal("DesiredDepth", 16, 16, 1e-4, "m", "Z*, depth of the object at the desired pose (moment servo)", 0),
    unsigned_signal("ConvergenceThreshold", 32, 16, 1e-5, "", "|s - s*| below which a step counts as converged", 0),
    unsigned_signal("ConvergenceSteps", 48, 8, 1.0, "", "consecutive converged steps to report convergence", 0),
    unsigned_signal("WatchdogPeriods", 56, 8, 1.0, "", "control periods without a measurement before a fault", 0),
    freshness_signal("SetTargetFreshness", 1),
    mac_signal("SetTargetMAC", 1),
};

// --- The catalogue ----------------------------------------------------------------------------
template <typename T, std::size_t N>
constexpr std::uint8_t count_of(const T (&/*unused*/)[N]) {
  return static_cast<std::uint8_t>(N);
}

enum MessageIndex : int {
  kControllerCommand,
  kControllerHeartbeat,
  kMomentSample,
  kObjectPose,
  kTrackingStatus,
  kCameraVelocity,
  kJointPosition,
  kSelectMode,
  kSetGain,
  kSetLimits,
  kSetTarget,
  kDesiredMoments,
  kDesiredPose,
  kJointVelocity,
  kFaultCounters,
  kSessionRequest,
  kSessionAnnounce,
  kArmJoinRequest,
  kArmJoinAnnounce,
  kArmJointPosition,
  kMessageCount
};

inline constexpr MessageSpec kMessages[kMessageCount] = {
    {"ControllerCommand", 0x010, 8, 0, Node::host, Node::controller, 2, kCommandSignals, count_of(kCommandSignals),
     prose("enable, disable, stop, clear fault"), Authentication::session},
    {"ControllerHeartbeat", 0x020, 8, 50, Node::controller, Node::host, 1, kHeartbeatSignals,
     count_of(kHeartbeatSignals), prose("supervisor state, mode, fault, error norm; also sent on every state change"),
     Authentication::none},
    {"MomentSample", 0x100, 8, kControlPeriodMs, Node::tracker, Node::controller, kMomentFrames, kMomentSignals,
     count_of(kMomentSignals), prose("image moments of the tracked object, one sample per image"), Authentication::session},
    {"ObjectPose", 0x110, 8, kControlPeriodMs, Node::tracker, Node::controller, kPoseFrames, kPoseSignals,
     count_of(kPoseSignals), prose("pose cMo of the tracked object with its quality, one sample per image"),
     Authentication::session},
    {"TrackingStatus", 0x120, 8, 100, Node::tracker, Node::controller, 2, kTrackingSignals, count_of(kTrackingSignals),
     prose("state of the tracker"), Authentication::session},
    {"CameraVelocity", 0x180, 8, kControlPeriodMs, Node::controller, Node::arm, 3, kVelocitySignals,
     count_of(kVelocitySignals), prose("camera velocity commanded to the arm in the last step"), Authentication::session},
    {"JointPosition", 0x190, 8, kJointTelemetryPeriodMs, Node::controller, Node::host, 3, kJointPositionSignals,
     count_of(kJointPositionSignals), prose("joint positions read in the last step (none from a bus-only arm)"),
     Authentication::none},
    {"SelectMode", 0x200, 8, 0, Node::host, Node::controller, 2, kSelectModeSignals, count_of(kSelectModeSignals),
     prose("servo mode, moment-feature choices, motion compensation"), Authentication::session},
    {"SetGain", 0x201, 8, 0, Node::host, Node::controller, 2, kSetGainSignals, count_of(kSetGainSignals),
     prose("control gain"), Authentication::session},
    {"SetLimits", 0x202, 8, 0, Node::host, Node::controller, 2, kSetLimitsSignals, count_of(kSetLimitsSignals),
     prose("velocity limits and conditioning bound"), Authentication::session},
    {"SetTarget", 0x203, 8, 0, Node::host, Node::controller, 2, kSetTargetSignals, count_of(kSetTargetSignals),
     prose("desired depth, convergence test, watchdog"), Authentication::session},
    {"DesiredMoments", 0x210, 8, 0, Node::host, Node::controller, kMomentFrames, kMomentSignals,
     count_of(kMomentSignals), prose("moments of the object in the desired image (s* and L*)"), Authentication::session},
    {"DesiredPose", 0x220, 8, 0, Node::host, Node::controller, kPoseFrames, kPoseSignals, count_of(kPoseSignals),
     prose("desired pose c*Mo of the object for the 2-1/2D servo"), Authentication::session},
    {"JointVelocity", 0x300, 8, 100, Node::controller, Node::host, 2, kJointVelocitySignals,
     count_of(kJointVelocitySignals), prose("joint velocities read in the last step"), Authentication::none},
    {"FaultCounters", 0x310, 8, 1000, Node::controller, Node::host, 4, kFaultCounterSignals,
     count_of(kFaultCounterSignals), prose("receive-side error counters"), Authentication::none},
    {"SessionRequest", 0x011, 8, 0, Node::host, Node::controller, 2, kSessionRequestSignals,
     count_of(kSessionRequestSignals), prose("asks for a new session (refused while the arm may move)"),
     Authentication::handshake},
    {"SessionAnnounce", 0x021, 8, 1000, Node::controller, Node::host, 3, kSessionAnnounceSignals,
     count_of(kSessionAnnounceSignals), prose("the controller's session value; also sent at once when a request starts one"),
     Authentication::handshake},
    {"ArmJoinRequest", 0x012, 8, 0, Node::arm, Node::controller, 2, kArmJoinRequestSignals,
     count_of(kArmJoinRequestSignals), prose("an arm node asks where the CameraVelocity stream is (the session stays)"),
     Authentication::handshake},
    {"ArmJoinAnnounce", 0x022, 8, 0, Node::controller, Node::arm, 3, kArmJoinAnnounceSignals,
     count_of(kArmJoinAnnounceSignals), prose("session and next CameraVelocity freshness, for the arm that asked"),
     Authentication::handshake},
    {"ArmJointPosition", 0x191, 8, kJointTelemetryPeriodMs, Node::arm, Node::host, 3, kArmJointPositionSignals,
     count_of(kArmJointPositionSignals), prose("joint positions of an arm node on the bus"), Authentication::none},
};

constexpr const MessageSpec& message(MessageIndex index) { return kMessages[index]; }
constexpr std::uint16_t id_of(MessageIndex index) { return kMessages[index].id; }

// The catalogue entry of an identifier, or nullptr.
constexpr const MessageSpec* find_message(std::uint16_t id) {
  for (const MessageSpec& m : kMessages) {
    // cppcheck-suppress useStlAlgorithm ; std::find_if is constexpr only from C++20
    if (m.id == id) return &m;
  }
  return nullptr;
}

}  // namespace vservo::protocol
