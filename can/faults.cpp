#include "can/faults.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace can {

namespace {

using Params = std::map<std::string, std::string>;

[[noreturn]] void fail(const std::string &spec, const std::string &why) {
    throw FaultSpecError("bad CAN fault \"" + spec + "\": " + why);
}

std::vector<std::string> split(const std::string &s, char sep) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == sep) {
            out.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    return out;
}

// KIND[@key=value][:key=value]... ; each key once, each from the allowed set.
Params parse_params(const std::string &spec, const std::string &body, const std::set<std::string> &allowed) {
    Params p;
    if (body.empty())
        return p;
    for (const std::string &item : split(body, ':')) {
        size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            fail(spec, "expected key=value, got '" + item + "'");
        std::string key = item.substr(0, eq);
        if (!allowed.count(key)) {
            std::string list;
            for (const auto &k : allowed)
                list += (list.empty() ? "" : ", ") + k;
            fail(spec, "unknown key '" + key + "' (expected " + list + ")");
        }
        if (!p.emplace(key, item.substr(eq + 1)).second)
            fail(spec, "key '" + key + "' given twice");
    }
    return p;
}

uint64_t unsigned_value(const std::string &spec, const std::string &key, const std::string &v) {
    bool hex = v.size() > 2 && v[0] == '0' && (v[1] == 'x' || v[1] == 'X');
    const char *begin = v.data() + (hex ? 2 : 0), *end = v.data() + v.size();
    uint64_t out = 0;
    auto [ptr, ec] = std::from_chars(begin, end, out, hex ? 16 : 10);
    if (v.empty() || ec != std::errc() || ptr != end)
        fail(spec, key + "=" + v + " is not a number");
    return out;
}

uint64_t time_value(const std::string &spec, const std::string &key, const std::string &v) {
    auto t = parse_duration_ns(v);
    if (!t)
        fail(spec, key + "=" + v + " is not a time (e.g. 250us, 1.5ms, 2s)");
    return *t;
}

struct Reader {
    const std::string &spec;
    Params p;
    bool has(const char *k) const { return p.count(k) != 0; }
    const std::string &need(const char *k) const {
        auto it = p.find(k);
        if (it == p.end())
            fail(spec, std::string("missing ") + k + "=");
        return it->second;
    }
    uint64_t time(const char *k) const { return time_value(spec, k, need(k)); }
    uint64_t time_or(const char *k, uint64_t dflt) const { return has(k) ? time(k) : dflt; }
    uint64_t number(const char *k) const { return unsigned_value(spec, k, need(k)); }
    int node() const {
        uint64_t n = number("node");
        if (n > 1000000)
            fail(spec, "node=" + need("node") + " is out of range");
        return static_cast<int>(n);
    }
    int node_or_all() const { return has("node") ? node() : kAllNodes; }
    bool flag(const char *k) const {
        if (!has(k))
            return false;
        const std::string &v = need(k);
        if (v != "0" && v != "1")
            fail(spec, std::string(k) + "=" + v + " must be 0 or 1");
        return v == "1";
    }
    void span(uint64_t from, uint64_t to) const {
        if (to <= from)
            fail(spec, "to= must be later than from=");
    }
};

uint64_t probability_threshold(const std::string &spec, const std::string &v) {
    double p = 0;
    auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), p);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size() || !(p > 0 && p <= 1))
        fail(spec, "p=" + v + " must be a probability in (0, 1]");
    return p >= 1 ? UINT64_MAX : static_cast<uint64_t>(std::ldexp(p, 64));
}

Fault bitflip(const Reader &r) {
    if (r.has("t") == r.has("p"))
        r.has("t") ? fail(r.spec, "give t= or p=, not both") : fail(r.spec, "missing t= or p=");
    if (r.has("t")) {
        if (r.has("seed") || r.has("from") || r.has("to"))
            fail(r.spec, "seed=, from= and to= go with p=, not t=");
        return BitFlipAt{r.time("t"), r.node_or_all()};
    }
    BitFlipRate f{probability_threshold(r.spec, r.need("p")), r.number("seed"), r.node_or_all(), r.time_or("from", 0),
                  r.time_or("to", kForever)};
    r.span(f.from, f.to);
    return f;
}

Frame babble_frame(const Reader &r) {
    Frame f;
    f.extended = r.flag("ext");
    f.remote = r.flag("rtr");
    uint64_t id = r.number("id");
    if (id > (f.extended ? 0x1FFFFFFFu : 0x7FFu))
        fail(r.spec, "id=" + r.need("id") + (f.extended ? " exceeds 29 bits" : " exceeds 11 bits (add ext=1)"));
    f.id = static_cast<uint32_t>(id);
    if (f.remote) {
        if (r.has("data"))
            fail(r.spec, "a remote frame (rtr=1) carries no data=");
        uint64_t dlc = r.has("dlc") ? r.number("dlc") : 0;
        if (dlc > 8)
            fail(r.spec, "dlc= must be 0..8");
        f.dlc = static_cast<uint8_t>(dlc);
        return f;
    }
    if (r.has("dlc"))
        fail(r.spec, "dlc= is for remote frames; a data frame's length is its data=");
    std::string hex = r.has("data") ? r.need("data") : "";
    if (hex.size() % 2 || hex.size() > 16)
        fail(r.spec, "data=" + hex + " must be 0 to 8 bytes of hex digits");
    for (size_t i = 0; i < hex.size(); i += 2) {
        unsigned byte = 0;
        auto [ptr, ec] = std::from_chars(hex.data() + i, hex.data() + i + 2, byte, 16);
        if (ec != std::errc() || ptr != hex.data() + i + 2)
            fail(r.spec, "data=" + hex + " must be hex digits");
        f.data[i / 2] = static_cast<uint8_t>(byte);
    }
    f.dlc = static_cast<uint8_t>(hex.size() / 2);
    return f;
}

} // namespace

std::optional<uint64_t> parse_duration_ns(const std::string &text) {
    static const std::pair<const char *, uint64_t> units[] = {
        {"ns", 1}, {"us", 1000}, {"ms", 1000000}, {"s", 1000000000}};
    for (const auto &[suffix, scale] : units) {
        std::string u = suffix;
        if (text.size() <= u.size() || text.compare(text.size() - u.size(), u.size(), u) != 0)
            continue;
        std::string num = text.substr(0, text.size() - u.size());
        size_t dot = num.find('.');
        std::string whole = num.substr(0, dot), frac = dot == std::string::npos ? "" : num.substr(dot + 1);
        if (whole.empty() || (dot != std::string::npos && frac.empty()))
            return std::nullopt;
        uint64_t w = 0, f = 0, fscale = 1;
        for (char c : whole + frac)
            if (c < '0' || c > '9')
                return std::nullopt;
        auto [p1, e1] = std::from_chars(whole.data(), whole.data() + whole.size(), w);
        if (e1 != std::errc() || w > UINT64_MAX / scale / 2)
            return std::nullopt;
        for (char c : frac) {
            if (fscale >= scale) // finer than a nanosecond
                return std::nullopt;
            f = f * 10 + static_cast<uint64_t>(c - '0');
            fscale *= 10;
        }
        return w * scale + f * (scale / fscale);
    }
    return std::nullopt;
}

Fault parse_fault(const std::string &spec) {
    size_t cut = spec.find_first_of(":@");
    std::string kind = spec.substr(0, cut);
    std::string body = cut == std::string::npos ? "" : spec.substr(cut + 1);
    if (kind == "bitflip") {
        Reader r{spec, parse_params(spec, body, {"t", "p", "seed", "node", "from", "to"})};
        return bitflip(r);
    }
    if (kind == "disconnect") {
        Reader r{spec, parse_params(spec, body, {"node", "from", "to"})};
        Disconnect d{r.node(), r.time("from"), r.time_or("to", kForever)};
        r.span(d.from, d.to);
        return d;
    }
    if (kind == "noack") {
        Reader r{spec, parse_params(spec, body, {"from", "to"})};
        NoAck n{r.time_or("from", 0), r.time_or("to", kForever)};
        r.span(n.from, n.to);
        return n;
    }
    if (kind == "babble") {
        Reader r{spec, parse_params(spec, body, {"node", "id", "ext", "rtr", "dlc", "data", "from", "to"})};
        Babble b{r.node(), babble_frame(r), r.time_or("from", 0), r.time_or("to", kForever)};
        r.span(b.from, b.to);
        return b;
    }
    if (kind == "stuck-dominant") {
        Reader r{spec, parse_params(spec, body, {"from", "to"})};
        StuckDominant s{r.time("from"), r.time("to")};
        r.span(s.from, s.to);
        return s;
    }
    fail(spec, "unknown kind '" + kind + "' (expected bitflip, disconnect, noack, babble, stuck-dominant)");
}

} // namespace can
