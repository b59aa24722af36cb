package org.starl.runtime.position;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.InetAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SourceFilterTest {

    private static InetAddress ip(String literal) throws UnknownHostException {
        return InetAddress.getByName(literal);
    }

    private static SourceFilter of(String... ranges) {
        List<AddressRange> parsed = new ArrayList<>();
        for (String range : ranges) {
            parsed.add(AddressRange.parse(range));
        }
        return SourceFilter.of(parsed);
    }

    @Test
    void anIpv4AddressMatchesItselfOnly() throws Exception {
        AddressRange one = AddressRange.parse("10.0.0.5");
        assertThat(one.contains(ip("10.0.0.5"))).isTrue();
        assertThat(one.contains(ip("10.0.0.6"))).isFalse();
        assertThat(one.contains(ip("::1"))).isFalse();
        assertThat(one).hasToString("10.0.0.5");
    }

    @Test
    void ipv4CidrBlocks() throws Exception {
        AddressRange lan = AddressRange.parse("10.0.0.0/24");
        assertThat(lan.contains(ip("10.0.0.0"))).isTrue();
        assertThat(lan.contains(ip("10.0.0.255"))).isTrue();
        assertThat(lan.contains(ip("10.0.1.0"))).isFalse();
        AddressRange odd = AddressRange.parse("192.168.1.64/27");
        assertThat(odd.contains(ip("192.168.1.64"))).isTrue();
        assertThat(odd.contains(ip("192.168.1.95"))).isTrue();
        assertThat(odd.contains(ip("192.168.1.96"))).isFalse();
        assertThat(odd.contains(ip("192.168.1.63"))).isFalse();
        // Host bits set in the written network do not matter.
        assertThat(AddressRange.parse("10.1.2.3/8").contains(ip("10.200.0.1"))).isTrue();
        assertThat(AddressRange.parse("0.0.0.0/0").contains(ip("203.0.113.9"))).isTrue();
        assertThat(AddressRange.parse("0.0.0.0/0").contains(ip("2001:db8::1"))).isFalse();
    }

    @Test
    void ipv6LiteralsAndBlocks() throws Exception {
        assertThat(AddressRange.parse("::1").contains(ip("::1"))).isTrue();
        assertThat(AddressRange.parse("::1").contains(ip("127.0.0.1"))).isFalse();
        AddressRange doc = AddressRange.parse("2001:db8::/32");
        assertThat(doc.contains(ip("2001:db8:ffff::42"))).isTrue();
        assertThat(doc.contains(ip("2001:db9::1"))).isFalse();
        AddressRange linkLocal = AddressRange.parse("fe80::/10");
        assertThat(linkLocal.contains(ip("febf::1"))).isTrue();
        assertThat(linkLocal.contains(ip("fec0::1"))).isFalse();
        assertThat(AddressRange.parse("2001:DB8:0:0:0:0:0:7").contains(ip("2001:db8::7"))).isTrue();
        assertThat(AddressRange.parse("2001:db8::7/128").contains(ip("2001:db8::8"))).isFalse();
        assertThat(AddressRange.parse("::/0").contains(ip("2001:db8::8"))).isTrue();
    }

    @Test
    void anIpv4AddressMatchesItsMappedForm() throws Exception {
        AddressRange mapped = AddressRange.parse("::ffff:10.0.0.0/120");
        assertThat(mapped.contains(ip("10.0.0.77"))).isTrue();
        assertThat(mapped.contains(ip("10.0.1.77"))).isFalse();
        assertThat(AddressRange.parse("::ffff:a00:5").contains(ip("10.0.0.5"))).isTrue();
        byte[] mappedBytes = new byte[16];
        mappedBytes[10] = (byte) 0xFF;
        mappedBytes[11] = (byte) 0xFF;
        mappedBytes[12] = 10;
        mappedBytes[15] = 5;
        java.net.Inet6Address sender = java.net.Inet6Address.getByAddress(null, mappedBytes, -1);
        assertThat(AddressRange.parse("10.0.0.5").contains(sender)).isTrue();
    }

    @Test
    void badRangesAreRefusedSayingWhy() {
        assertThatThrownBy(() -> AddressRange.parse("robots.lab")).hasMessageContaining("'robots.lab' is not an IP "
                + "address").hasMessageContaining("host names are not accepted");
        assertThatThrownBy(() -> AddressRange.parse("10.0.0.256")).hasMessageContaining("256 is not a number 0..255");
        assertThatThrownBy(() -> AddressRange.parse("10.0.0/24")).hasMessageContaining("is not an IP address");
        assertThatThrownBy(() -> AddressRange.parse("10.0.0.0/33")).hasMessageContaining("0..32, was 33");
        assertThatThrownBy(() -> AddressRange.parse("10.0.0.0/")).hasMessageContaining("prefix");
        assertThatThrownBy(() -> AddressRange.parse("10.0.0.0/-1")).hasMessageContaining("prefix");
        assertThatThrownBy(() -> AddressRange.parse("::/129")).hasMessageContaining("0..128, was 129");
        assertThatThrownBy(() -> AddressRange.parse("1::2::3")).hasMessageContaining("not an IPv6 address");
        assertThatThrownBy(() -> AddressRange.parse("1:2:3:4:5:6:7")).hasMessageContaining("not an IPv6 address");
        assertThatThrownBy(() -> AddressRange.parse("1:2:3:4:5:6:7:8:9")).hasMessageContaining("not an IPv6");
        assertThatThrownBy(() -> AddressRange.parse("12345::")).hasMessageContaining("not an IPv6 address");
        assertThatThrownBy(() -> AddressRange.parse("fe80::1%eth0")).hasMessageContaining("zone");
        assertThatThrownBy(() -> AddressRange.parse("")).hasMessageContaining("empty");
        assertThatThrownBy(() -> SourceFilter.of(new ArrayList<>())).hasMessageContaining("at least one");
    }

    @Test
    void aFilterBelievesItsRangesOnlyAndAnyBelievesAll() throws Exception {
        SourceFilter filter = of("10.0.0.5", "192.168.7.0/24", "fd00::/8");
        assertThat(filter.accepts(ip("10.0.0.5"))).isTrue();
        assertThat(filter.accepts(ip("192.168.7.200"))).isTrue();
        assertThat(filter.accepts(ip("fd12::1"))).isTrue();
        assertThat(filter.accepts(ip("10.0.0.6"))).isFalse();
        assertThat(filter.accepts(ip("127.0.0.1"))).isFalse();
        assertThat(filter.acceptsAny()).isFalse();
        assertThat(filter.ranges()).hasSize(3);
        assertThat(SourceFilter.ANY.accepts(ip("203.0.113.1"))).isTrue();
        assertThat(SourceFilter.ANY.acceptsAny()).isTrue();
        assertThat(SourceFilter.ANY.ranges()).isEmpty();
    }
}
