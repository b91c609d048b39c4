# Shared bash functions of the network-fault harness (docs/faults.md).
# Source it; every function prints what it does on stderr with the prefix
# "[net]" and works on names that start with "$CG_PREFIX-" (e.g. cg12345-a1).
#
# Topology: one namespace per "host" (the referee and each agent) with one
# interface eth0 (address 10.77.0.N/24, MAC 02:77:00:00:00:N, permanent ARP
# entries for every other host, multicast route 224.0.0.0/4 on eth0),
# joined by a veth pair to port pN of bridge br0 in the bridge namespace
# "$CG_PREFIX-br". Nothing is created in the root namespace: the veth ends are
# made directly inside their namespaces, so no name can clash with the
# machine's interfaces, and parallel runs (other prefixes) never meet.
#
# Faults, per host and per direction ("out" = host -> bridge, "in" = bridge -> host):
#   loss       nftables table "inet cgfault" in the host namespace: chains on the
#              output and input hooks drop UDP datagrams on eth0 with
#              `numgen random mod 1000 < N` (one decision per datagram: output
#              runs before IP fragmentation, input after reassembly).
#   bandwidth  tbf qdisc: "out" on the host's eth0, "in" on the bridge port pN.
#   partition  the bridge port pN set down (the host's cable pulled), later up.
# Deleting a namespace removes its links, nft tables and qdiscs; processes are
# killed first (`ip netns pids`), so tear-down leaves nothing behind.

CG_SUBNET="${CG_SUBNET:-10.77.0}"

cg_log() { echo "[net] $*" >&2; }

# cg_ns HOST -> the namespace name of HOST.
cg_ns() { echo "$CG_PREFIX-$1"; }

# cg_net_create HOST... : the bridge namespace and one namespace per host.
# Host N (1-based, in argument order) gets address $CG_SUBNET.N and port pN.
cg_net_create() {
  local br; br="$(cg_ns br)"
  ip netns add "$br" || return 1
  ip -n "$br" link set lo up
  ip -n "$br" link add br0 type bridge || return 1
  # No IGMP snooping (no querier here): multicast (SPDP discovery) floods.
  ip -n "$br" link set br0 type bridge multicast_snooping 0 2>/dev/null
  ip -n "$br" link set br0 up
  local n=0 host ns
  CG_HOSTS=()
  for host in "$@"; do
    n=$((n + 1))
    ns="$(cg_ns "$host")"
    ip netns add "$ns" || return 1
    ip -n "$ns" link set lo up
    ip link add eth0 netns "$ns" type veth peer name "p$n" netns "$br" || return 1
    ip -n "$br" link set "p$n" master br0
    ip -n "$br" link set "p$n" up
    ip -n "$ns" link set eth0 address "$(cg_mac $n)"
    ip -n "$ns" addr add "$CG_SUBNET.$n/24" dev eth0
    ip -n "$ns" link set eth0 up
    ip -n "$ns" route add 224.0.0.0/4 dev eth0
    CG_HOSTS+=("$host")
    eval "CG_PORT_${n}=$host"
    cg_log "host $host: namespace $ns, eth0 $CG_SUBNET.$n/24 <-> $br port p$n"
  done
  # Permanent ARP entries: a host whose link was down (a partition) would
  # otherwise have lost its neighbours and wait up to 1 s (ARP retransmit
  # time) after the link is back before it can send; so a partition lasts
  # exactly as long as the link is down.
  local a b
  for a in $(seq 1 $n); do
    for b in $(seq 1 $n); do
      [ "$a" = "$b" ] && continue
      ip -n "$(cg_ns "${CG_HOSTS[$((a - 1))]}")" neigh replace "$CG_SUBNET.$b" \
        lladdr "$(cg_mac $b)" dev eth0 nud permanent
    done
  done
}

# cg_mac N -> the MAC address of host N (locally administered).
cg_mac() { printf '02:77:00:00:00:%02x' "$1"; }

# cg_port HOST -> the bridge port name (pN) of HOST.
cg_port() {
  local n=0 host
  for host in "${CG_HOSTS[@]}"; do
    n=$((n + 1))
    if [ "$host" = "$1" ]; then echo "p$n"; return 0; fi
  done
  echo "cg_port: unknown host $1" >&2
  return 1
}

# cg_exec HOST CMD... : runs CMD in HOST's namespace (exec: same pid).
cg_exec() {
  local ns; ns="$(cg_ns "$1")"; shift
  exec ip netns exec "$ns" "$@"
}

# cg_loss HOST in|out RATE : drops RATE (0..1) of HOST's UDP datagrams in that direction.
cg_loss() {
  local host="$1" dir="$2" rate="$3" ns per_mille hook iface
  ns="$(cg_ns "$host")"
  per_mille="$(awk -v r="$rate" 'BEGIN { printf "%d", r * 1000 + 0.5 }')"
  if [ "$dir" = out ]; then hook=output iface=oifname; else hook=input iface=iifname; fi
  ip netns exec "$ns" nft add table inet cgfault
  ip netns exec "$ns" nft "add chain inet cgfault $dir { type filter hook $hook priority 0 ; policy accept ; }"
  ip netns exec "$ns" nft flush chain inet cgfault "$dir"
  if [ "$per_mille" -gt 0 ]; then
    ip netns exec "$ns" nft add rule inet cgfault "$dir" "$iface" eth0 meta l4proto udp \
      numgen random mod 1000 "<" "$per_mille" counter drop
  fi
  cg_log "host $host: drop $per_mille/1000 of UDP datagrams $dir (nft inet cgfault $dir)"
}

# cg_ip HOST -> HOST's address.
cg_ip() {
  local n=0 host
  for host in "${CG_HOSTS[@]}"; do
    n=$((n + 1))
    if [ "$host" = "$1" ]; then echo "$CG_SUBNET.$n"; return 0; fi
  done
  return 1
}

# cg_hold HOST FROM : HOST drops every user-data datagram from host FROM (a
# one-way cut of samples, heartbeats and acknowledgements), but not FROM's
# discovery and liveliness traffic. RTPS's port mapping (7400 + 250 domain +
# offset) gives user traffic the odd ports (offsets 1 and 11 + 2 participant) and
# discovery (SPDP, SEDP, the participant liveliness messages and, with DDS
# Security, the authentication and key exchange) the even ones (0, 10 + 2
# participant). Dropping FROM's announcements too would make HOST drop FROM as a
# participant once the participant lease (20 s in udp_faults.xml) passes, and
# with it every match with FROM's readers: HOST's samples would then never reach
# FROM, even after the hold.
cg_hold() {
  local ns; ns="$(cg_ns "$1")"
  ip netns exec "$ns" nft add table inet cgfault
  ip netns exec "$ns" nft "add chain inet cgfault hold { type filter hook input priority -10 ; policy accept ; }"
  ip netns exec "$ns" nft add rule inet cgfault hold ip saddr "$(cg_ip "$2")" udp dport and 1 == 1 counter drop
  cg_log "host $1: drops every user-data datagram from $2 ($(cg_ip "$2"); odd RTPS ports)"
}

# cg_unhold HOST : undoes cg_hold.
cg_unhold() {
  ip netns exec "$(cg_ns "$1")" nft delete chain inet cgfault hold 2>/dev/null
  cg_log "host $1: receives from every host again"
}

# cg_loss_counts HOST : "dropped_out dropped_in" datagram counts of HOST's loss rules.
cg_loss_counts() {
  local ns dir c out=""
  ns="$(cg_ns "$1")"
  for dir in out in; do
    c="$(ip netns exec "$ns" nft list chain inet cgfault "$dir" 2>/dev/null |
         sed -n 's/.*counter packets \([0-9]*\).*/\1/p' | head -1)"
    out="$out ${c:-0}"
  done
  echo $out
}

# cg_bandwidth HOST in|out RATE : tbf at RATE (tc syntax, e.g. 1mbit) on that direction.
cg_bandwidth() {
  local host="$1" dir="$2" rate="$3" ns dev
  if [ "$dir" = out ]; then ns="$(cg_ns "$host")" dev=eth0
  else ns="$(cg_ns br)" dev="$(cg_port "$host")" || return 1; fi
  ip netns exec "$ns" tc qdisc replace dev "$dev" root tbf rate "$rate" burst 32kbit latency 400ms ||
    return 1
  cg_log "host $host: bandwidth $dir limited to $rate (tbf on $ns/$dev)"
}

# cg_link HOST down|up : sets HOST's bridge port down (partition) or up again.
cg_link() {
  local host="$1" state="$2" port
  port="$(cg_port "$host")" || return 1
  ip -n "$(cg_ns br)" link set "$port" "$state"
  cg_log "host $host: link $state ($(cg_ns br)/$port)"
}

# cg_kill_ns_processes NS : SIGKILL every process in namespace NS.
cg_kill_ns_processes() {
  local pids
  pids="$(ip netns pids "$1" 2>/dev/null)"
  [ -n "$pids" ] && kill -KILL $pids 2>/dev/null
  return 0
}

# cg_net_destroy : kills what still runs in this prefix's namespaces, deletes them.
cg_net_destroy() {
  local ns
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep "^$CG_PREFIX-"); do
    cg_kill_ns_processes "$ns"
  done
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep "^$CG_PREFIX-"); do
    ip netns del "$ns" 2>/dev/null
  done
  if ip netns list 2>/dev/null | awk '{print $1}' | grep -q "^$CG_PREFIX-"; then
    cg_log "tear-down: namespaces of $CG_PREFIX left behind"
    return 1
  fi
  cg_log "tear-down: namespaces of $CG_PREFIX deleted"
}

# cg_cleanup_stale : removes leftovers of killed runs: namespaces cg<PID>-* whose
# run (PID) is gone (their processes are killed first).
cg_cleanup_stale() {
  local ns pid count=0
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E '^cg[0-9]+-'); do
    pid="${ns%%-*}"; pid="${pid#cg}"
    if ! kill -0 "$pid" 2>/dev/null; then
      cg_kill_ns_processes "$ns"
      ip netns del "$ns" 2>/dev/null && count=$((count + 1))
    fi
  done
  cg_log "cleanup: $count stale namespace(s) removed"
}

# cg_available : 0 when we are root and can create a namespace.
cg_available() {
  [ "$(id -u)" = 0 ] || { echo "not root"; return 1; }
  command -v ip >/dev/null || { echo "no ip command"; return 1; }
  command -v nft >/dev/null || { echo "no nft command (package nftables)"; return 1; }
  local probe="cgprobe$$"
  ip netns add "$probe" 2>/dev/null || { echo "ip netns add fails"; return 1; }
  ip netns del "$probe"
  return 0
}
