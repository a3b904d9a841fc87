<?xml version="1.0" encoding="UTF-8"?>
<!-- town01: vehicle types and background routes (tasks/towns/build_towns.py) -->
<routes>
    <vType id="background" sigma="0.5" speedDev="0.1" length="4.5" minGap="2.5"/>
    <vType id="ego" sigma="0" speedDev="0" length="4.5" minGap="2.5" color="1,0,0"/>
    <route id="bg0" edges="B3A3 A3A4 A4B4 B4C4 C4D4"/>
    <route id="bg1" edges="B3C3 C3C2 C2B2 B2B3"/>
    <route id="bg2" edges="A3A2 A2B2 B2B3 B3B4 B4C4 C4C3"/>
    <route id="bg3" edges="B2A2 A2A1 A1B1 B1B0 B0A0 A0A1"/>
    <route id="bg4" edges="B1B0 B0C0 C0C1 C1B1 B1A1 A1A0"/>
    <route id="bg5" edges="D1E1 E1E2 E2E3 E3F3 F3F4 F4E4"/>
    <route id="bg6" edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg7" edges="C3C4 C4B4 B4B3 B3B2 B2C2 C2C1"/>
    <route id="bg8" edges="F4F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg9" edges="D3D4 D4C4 C4C3 C3C2 C2D2"/>
    <route id="bg10" edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    <route id="bg11" edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg12" edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg13" edges="C0C1 C1B1 B1A1 A1A0"/>
    <route id="bg14" edges="B2A2 A2A1 A1B1 B1B0 B0A0"/>
    <route id="bg15" edges="F1E1 E1D1 D1C1 C1B1 B1A1"/>
    <route id="bg16" edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D4 D4C4"/>
    <route id="bg17" edges="B2B3 B3C3 C3D3 D3D4"/>
    <route id="bg18" edges="D0E0 E0F0 F0F1 F1E1"/>
    <route id="bg19" edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    <route id="bg20" edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg21" edges="F1F0 F0E0 E0E1 E1E2"/>
    <route id="bg22" edges="F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    <route id="bg23" edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2F3"/>
    <route id="bg24" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E1"/>
    <route id="bg25" edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4"/>
    <route id="bg26" edges="D3E3 E3E2 E2D2 D2D1 D1D0 D0C0"/>
    <route id="bg27" edges="D2E2 E2E1 E1D1 D1C1"/>
    <route id="bg28" edges="F0F1 F1E1 E1D1 D1D2 D2D3 D3D4"/>
    <route id="bg29" edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D3"/>
    <route id="bg30" edges="E1E2 E2D2 D2C2 C2C1"/>
    <route id="bg31" edges="B3C3 C3C4 C4B4 B4A4 A4A3"/>
    <route id="bg32" edges="D4D3 D3D2 D2C2 C2C3 C3D3"/>
    <route id="bg33" edges="E2D2 D2C2 C2C3 C3D3"/>
    <route id="bg34" edges="F1F2 F2E2 E2D2 D2D3 D3C3"/>
    <route id="bg35" edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1C1 C1C0"/>
    <route id="bg36" edges="E0D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    <route id="bg37" edges="B1B0 B0C0 C0C1 C1C2 C2D2 D2E2 E2F2 F2F3"/>
    <route id="bg38" edges="B1B2 B2C2 C2D2 D2E2"/>
    <route id="bg39" edges="D2C2 C2C1 C1D1 D1D2 D2D3 D3C3"/>
    <route id="bg40" edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    <route id="bg41" edges="B0B1 B1C1 C1C0 C0D0 D0D1 D1C1"/>
    <route id="bg42" edges="F0E0 E0D0 D0D1 D1D2 D2C2 C2C1"/>
    <route id="bg43" edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    <route id="bg44" edges="C2D2 D2D3 D3D4 D4E4 E4E3"/>
    <route id="bg45" edges="A2A1 A1B1 B1C1 C1C2 C2B2 B2B1"/>
    <route id="bg46" edges="C1C2 C2B2 B2B1 B1C1 C1C0 C0B0 B0B1"/>
    <route id="bg47" edges="E0F0 F0F1 F1E1 E1D1 D1C1 C1C2 C2B2"/>
    <route id="bg48" edges="A2A3 A3B3 B3C3 C3C2"/>
    <route id="bg49" edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg50" edges="A2B2 B2B3 B3C3 C3D3 D3D4 D4C4"/>
    <route id="bg51" edges="D2C2 C2B2 B2A2 A2A3 A3A4"/>
    <route id="bg52" edges="F3E3 E3D3 D3C3 C3C4 C4D4"/>
    <route id="bg53" edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1C2"/>
    <route id="bg54" edges="E3E2 E2E1 E1E0 E0D0"/>
    <route id="bg55" edges="E2F2 F2F3 F3E3 E3D3 D3C3 C3B3 B3B4"/>
    <route id="bg56" edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg57" edges="C1D1 D1E1 E1E0 E0D0"/>
    <route id="bg58" edges="E3E2 E2D2 D2C2 C2C1 C1D1"/>
    <route id="bg59" edges="F4E4 E4E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    <route id="bg60" edges="B2C2 C2C3 C3C4 C4B4"/>
    <route id="bg61" edges="E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    <route id="bg62" edges="F1F2 F2E2 E2E1 E1E0 E0F0"/>
    <route id="bg63" edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg64" edges="F4F3 F3E3 E3D3 D3C3 C3C4 C4B4"/>
    <route id="bg65" edges="B2A2 A2A1 A1B1 B1B2 B2C2 C2D2 D2D1"/>
    <route id="bg66" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg67" edges="D1E1 E1E2 E2D2 D2C2"/>
    <route id="bg68" edges="B4A4 A4A3 A3A2"/>
    <route id="bg69" edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    <route id="bg70" edges="F1E1 E1D1 D1D2 D2E2 E2E1"/>
    <route id="bg71" edges="A3B3 B3B2 B2C2 C2D2 D2E2 E2E1"/>
    <route id="bg72" edges="E1F1 F1F2 F2E2 E2E1 E1E0"/>
    <route id="bg73" edges="D2C2 C2C1 C1D1 D1D2 D2E2 E2E3 E3D3"/>
    <route id="bg74" edges="B0B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg75" edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    <route id="bg76" edges="A3A2 A2A1 A1B1 B1B0 B0C0 C0D0"/>
    <route id="bg77" edges="C1C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg78" edges="E4D4 D4D3 D3E3"/>
    <route id="bg79" edges="D4C4 C4C3 C3D3 D3E3 E3E2"/>
    <route id="bg80" edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    <route id="bg81" edges="D3E3 E3E2 E2D2 D2C2 C2C3 C3C4 C4D4"/>
    <route id="bg82" edges="E4E3 E3D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    <route id="bg83" edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    <route id="bg84" edges="C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg85" edges="B2B1 B1A1 A1A2 A2A3 A3B3 B3B4 B4A4 A4A3"/>
    <route id="bg86" edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    <route id="bg87" edges="A2B2 B2C2 C2D2 D2E2"/>
    <route id="bg88" edges="C2C3 C3D3 D3E3 E3E2"/>
    <route id="bg89" edges="E4E3 E3D3 D3C3 C3C2 C2C1 C1C0"/>
    <route id="bg90" edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0C0"/>
    <route id="bg91" edges="C1C0 C0B0 B0B1 B1A1 A1A2 A2B2 B2B1"/>
    <route id="bg92" edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    <route id="bg93" edges="D3C3 C3C2 C2D2 D2E2 E2E1"/>
    <route id="bg94" edges="C4D4 D4D3 D3E3 E3E4 E4D4"/>
    <route id="bg95" edges="B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg96" edges="A1B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg97" edges="C4C3 C3B3 B3A3"/>
    <route id="bg98" edges="D3E3 E3E2 E2E1 E1F1 F1F0"/>
    <route id="bg99" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    <route id="bg100" edges="E4E3 E3D3 D3C3 C3C2 C2B2 B2B3 B3C3"/>
    <route id="bg101" edges="C3C4 C4D4 D4D3 D3E3 E3F3 F3F2"/>
    <route id="bg102" edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    <route id="bg103" edges="D0E0 E0E1 E1D1 D1D2 D2D3 D3C3 C3C2"/>
    <route id="bg104" edges="F3E3 E3D3 D3D2 D2E2 E2E3"/>
    <route id="bg105" edges="D4D3 D3C3 C3C4 C4B4"/>
    <route id="bg106" edges="C1B1 B1B2 B2C2 C2C1"/>
    <route id="bg107" edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg108" edges="A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg109" edges="C4B4 B4A4 A4A3 A3B3 B3B4"/>
    <route id="bg110" edges="B3A3 A3A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg111" edges="F2E2 E2D2 D2C2 C2C1"/>
    <route id="bg112" edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg113" edges="B0B1 B1B2 B2C2 C2C1 C1B1"/>
    <route id="bg114" edges="B3B2 B2A2 A2A1 A1A0"/>
    <route id="bg115" edges="B2B1 B1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    <route id="bg116" edges="D0C0 C0B0 B0B1 B1C1"/>
    <route id="bg117" edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg118" edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3E3 E3E2"/>
    <route id="bg119" edges="F4E4 E4D4 D4C4 C4C3"/>
    <route id="bg120" edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    <route id="bg121" edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg122" edges="E1E2 E2D2 D2D1 D1E1 E1E0"/>
    <route id="bg123" edges="E1E0 E0D0 D0D1 D1D2 D2E2 E2F2 F2F1"/>
    <route id="bg124" edges="B3C3 C3D3 D3E3 E3E4"/>
    <route id="bg125" edges="C1C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2"/>
    <route id="bg126" edges="C0D0 D0D1 D1D2 D2E2 E2E1"/>
    <route id="bg127" edges="B0C0 C0C1 C1D1 D1E1 E1F1"/>
    <route id="bg128" edges="E4E3 E3E2 E2E1 E1F1 F1F0"/>
    <route id="bg129" edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg130" edges="E1E0 E0D0 D0D1 D1D2 D2E2 E2E3 E3D3"/>
    <route id="bg131" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    <route id="bg132" edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg133" edges="D4C4 C4C3 C3D3 D3D4 D4E4"/>
    <route id="bg134" edges="F3F4 F4E4 E4E3 E3D3"/>
    <route id="bg135" edges="C0C1 C1C2 C2B2 B2B1"/>
    <route id="bg136" edges="E0D0 D0D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg137" edges="D3E3 E3E2 E2D2 D2D3 D3D4 D4E4"/>
    <route id="bg138" edges="A2B2 B2B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg139" edges="D4C4 C4C3 C3C2 C2C1 C1D1"/>
    <route id="bg140" edges="E2E3 E3D3 D3C3 C3C4 C4D4"/>
    <route id="bg141" edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1C1"/>
    <route id="bg142" edges="E2F2 F2F3 F3E3 E3D3 D3C3 C3C2 C2C1"/>
    <route id="bg143" edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2E2 E2E1"/>
    <route id="bg144" edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4C4"/>
    <route id="bg145" edges="F3F4 F4E4 E4D4 D4C4 C4C3 C3B3 B3B4"/>
    <route id="bg146" edges="A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg147" edges="F2F3 F3E3 E3E2 E2E1 E1E0 E0D0"/>
    <route id="bg148" edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg149" edges="B2C2 C2C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg150" edges="C0B0 B0B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg151" edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    <route id="bg152" edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg153" edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    <route id="bg154" edges="C1B1 B1B2 B2B3 B3C3"/>
    <route id="bg155" edges="F2E2 E2E3 E3F3 F3F2"/>
    <route id="bg156" edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A2 A2B2"/>
    <route id="bg157" edges="E2D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg158" edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4"/>
    <route id="bg159" edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0A0"/>
    <route id="bg160" edges="E3E2 E2D2 D2C2 C2C3 C3D3 D3D2"/>
    <route id="bg161" edges="D1D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    <route id="bg162" edges="A0A1 A1B1 B1C1 C1C0"/>
    <route id="bg163" edges="A2B2 B2B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg164" edges="E0F0 F0F1 F1E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    <route id="bg165" edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg166" edges="C1C2 C2D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg167" edges="A4B4 B4B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    <route id="bg168" edges="C1B1 B1B2 B2C2 C2D2 D2E2"/>
    <route id="bg169" edges="D2E2 E2E1 E1D1 D1D0 D0E0 E0E1"/>
    <route id="bg170" edges="C4C3 C3D3 D3D2"/>
    <route id="bg171" edges="B3C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg172" edges="D1D2 D2C2 C2B2"/>
    <route id="bg173" edges="C2C1 C1D1 D1E1 E1E2 E2D2"/>
    <route id="bg174" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg175" edges="B2C2 C2C1 C1D1 D1E1 E1F1"/>
    <route id="bg176" edges="C4C3 C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg177" edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    <route id="bg178" edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    <route id="bg179" edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    <route id="bg180" edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3F3"/>
    <route id="bg181" edges="D3D2 D2C2 C2C3 C3D3"/>
    <route id="bg182" edges="E3F3 F3F2 F2E2 E2E1 E1D1 D1D2"/>
    <route id="bg183" edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg184" edges="B3A3 A3A2 A2B2 B2C2 C2D2"/>
    <route id="bg185" edges="F1F2 F2E2 E2D2 D2D1 D1D0"/>
    <route id="bg186" edges="B4B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg187" edges="C4B4 B4B3 B3A3 A3A2 A2A1 A1A0"/>
    <route id="bg188" edges="C4B4 B4B3 B3C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg189" edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    <route id="bg190" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    <route id="bg191" edges="A3A2 A2B2 B2C2 C2C3 C3B3 B3B2"/>
    <route id="bg192" edges="D1C1 C1C0 C0D0 D0D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg193" edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1"/>
    <route id="bg194" edges="D0D1 D1C1 C1B1 B1B0 B0C0 C0C1"/>
    <route id="bg195" edges="D0C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg196" edges="B2A2 A2A3 A3B3 B3B4 B4A4"/>
    <route id="bg197" edges="D1C1 C1C2 C2C3 C3D3 D3D4"/>
    <route id="bg198" edges="C3C2 C2D2 D2D3"/>
    <route id="bg199" edges="B2B1 B1C1 C1D1 D1D2"/>
    <route id="bg200" edges="B0C0 C0C1 C1B1 B1B2 B2C2 C2C1"/>
    <route id="bg201" edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg202" edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    <route id="bg203" edges="F0F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg204" edges="D4C4 C4C3 C3D3 D3D4"/>
    <route id="bg205" edges="C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg206" edges="A1A2 A2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg207" edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2B2"/>
    <route id="bg208" edges="F2F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    <route id="bg209" edges="B4C4 C4C3 C3C2 C2C1"/>
    <route id="bg210" edges="E2E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg211" edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg212" edges="B4B3 B3B2 B2B1 B1B0"/>
    <route id="bg213" edges="A3A4 A4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg214" edges="C4C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    <route id="bg215" edges="E1D1 D1D2 D2E2"/>
    <route id="bg216" edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4F4"/>
    <route id="bg217" edges="A4B4 B4C4 C4D4 D4D3"/>
    <route id="bg218" edges="E2D2 D2D1 D1E1 E1F1 F1F2"/>
    <route id="bg219" edges="D3E3 E3E2 E2D2 D2C2 C2C3 C3B3"/>
    <route id="bg220" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    <route id="bg221" edges="A4A3 A3B3 B3C3 C3C4 C4B4 B4B3"/>
    <route id="bg222" edges="E0F0 F0F1 F1F2 F2E2 E2E1 E1F1"/>
    <route id="bg223" edges="E1D1 D1D0 D0E0 E0E1 E1E2"/>
    <route id="bg224" edges="A0A1 A1A2 A2A3 A3B3 B3B4 B4C4 C4D4"/>
    <route id="bg225" edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    <route id="bg226" edges="A1B1 B1B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    <route id="bg227" edges="C0D0 D0D1 D1D2 D2D3"/>
    <route id="bg228" edges="E1E0 E0D0 D0D1 D1E1 E1E2 E2D2"/>
    <route id="bg229" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3D4"/>
    <route id="bg230" edges="E0E1 E1D1 D1C1 C1B1"/>
    <route id="bg231" edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg232" edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1A1 A1A2"/>
    <route id="bg233" edges="C0C1 C1C2 C2D2 D2D3 D3C3"/>
    <route id="bg234" edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg235" edges="B3B2 B2B1 B1A1"/>
    <route id="bg236" edges="F1F2 F2E2 E2E1 E1F1 F1F0"/>
    <route id="bg237" edges="A4A3 A3A2 A2A1 A1A0 A0B0"/>
    <route id="bg238" edges="E2F2 F2F1 F1E1 E1D1 D1D2"/>
    <route id="bg239" edges="B2C2 C2C3 C3B3 B3A3"/>
    <route id="bg240" edges="C0C1 C1D1 D1D0 D0E0"/>
    <route id="bg241" edges="C1C2 C2D2 D2D1 D1E1 E1E0 E0D0"/>
    <route id="bg242" edges="D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg243" edges="B1A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    <route id="bg244" edges="A3A2 A2A1 A1B1 B1B0"/>
    <route id="bg245" edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    <route id="bg246" edges="D1D2 D2C2 C2B2 B2B1 B1A1"/>
    <route id="bg247" edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    <route id="bg248" edges="B2C2 C2C3 C3C4 C4D4 D4E4"/>
    <route id="bg249" edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    <route id="bg250" edges="E2E3 E3D3 D3D2 D2D1"/>
    <route id="bg251" edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    <route id="bg252" edges="E4E3 E3D3 D3D2 D2D1 D1E1"/>
    <route id="bg253" edges="A3B3 B3B2 B2C2 C2C3 C3B3"/>
    <route id="bg254" edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    <route id="bg255" edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1"/>
    <route id="bg256" edges="B1C1 C1C2 C2B2 B2A2 A2A3"/>
    <route id="bg257" edges="C2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg258" edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg259" edges="B1B2 B2C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    <route id="bg260" edges="D2D3 D3E3 E3E2 E2E1 E1E0"/>
    <route id="bg261" edges="D4C4 C4B4 B4B3 B3C3"/>
    <route id="bg262" edges="D0E0 E0E1 E1D1 D1D2 D2C2"/>
    <route id="bg263" edges="D3D4 D4C4 C4C3 C3D3 D3E3"/>
    <route id="bg264" edges="C0B0 B0B1 B1A1 A1A0 A0B0 B0C0"/>
    <route id="bg265" edges="C0C1 C1D1 D1D0 D0C0 C0B0"/>
    <route id="bg266" edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg267" edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg268" edges="F3F4 F4E4 E4E3 E3E2 E2F2 F2F1 F1E1"/>
    <route id="bg269" edges="F4E4 E4D4 D4D3 D3D2 D2D1 D1C1"/>
    <route id="bg270" edges="E3F3 F3F4 F4E4 E4E3"/>
    <route id="bg271" edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4"/>
    <route id="bg272" edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg273" edges="C2D2 D2D1 D1D0"/>
    <route id="bg274" edges="D0D1 D1C1 C1C0"/>
    <route id="bg275" edges="B0C0 C0C1 C1D1 D1E1 E1E2"/>
    <route id="bg276" edges="B0C0 C0C1 C1C2 C2D2 D2D1"/>
    <route id="bg277" edges="B3B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg278" edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3"/>
    <route id="bg279" edges="E1E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    <route id="bg280" edges="B0B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg281" edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg282" edges="E0E1 E1D1 D1D0 D0C0 C0C1"/>
    <route id="bg283" edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    <route id="bg284" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    <route id="bg285" edges="C1C0 C0D0 D0D1 D1D2 D2C2"/>
    <route id="bg286" edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    <route id="bg287" edges="C2B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg288" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    <route id="bg289" edges="A1A2 A2B2 B2B1 B1B0"/>
    <route id="bg290" edges="A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg291" edges="E0F0 F0F1 F1E1 E1D1 D1D2 D2D3 D3C3"/>
    <route id="bg292" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B3"/>
    <route id="bg293" edges="F0F1 F1F2 F2F3"/>
    <route id="bg294" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    <route id="bg295" edges="A3B3 B3B2 B2C2 C2C3"/>
    <route id="bg296" edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    <route id="bg297" edges="E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg298" edges="E2D2 D2C2 C2C1 C1B1"/>
    <route id="bg299" edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg300" edges="A2A1 A1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg301" edges="E0D0 D0C0 C0B0"/>
    <route id="bg302" edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg303" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    <route id="bg304" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg305" edges="C2D2 D2D3 D3C3"/>
    <route id="bg306" edges="B3C3 C3C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg307" edges="D2D1 D1D0 D0C0 C0C1 C1D1"/>
    <route id="bg308" edges="F0F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg309" edges="D2E2 E2E1 E1D1 D1C1 C1C0 C0B0 B0B1"/>
    <route id="bg310" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    <route id="bg311" edges="E2E3 E3F3 F3F2 F2F1 F1F0"/>
    <route id="bg312" edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg313" edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    <route id="bg314" edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    <route id="bg315" edges="B4C4 C4C3 C3C2 C2D2 D2E2"/>
    <route id="bg316" edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg317" edges="F2E2 E2D2 D2D3 D3E3"/>
    <route id="bg318" edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    <route id="bg319" edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3"/>
    <route id="bg320" edges="B1A1 A1A2 A2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg321" edges="D2D1 D1E1 E1E2 E2E3 E3E4"/>
    <route id="bg322" edges="C4D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0"/>
    <route id="bg323" edges="B3C3 C3C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg324" edges="A4A3 A3A2 A2B2"/>
    <route id="bg325" edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    <route id="bg326" edges="D3C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg327" edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg328" edges="B1B2 B2C2 C2C1 C1B1 B1A1 A1A2"/>
    <route id="bg329" edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    <route id="bg330" edges="C2C3 C3B3 B3A3 A3A4 A4B4"/>
    <route id="bg331" edges="C0D0 D0D1 D1E1 E1E2"/>
    <route id="bg332" edges="D4C4 C4B4 B4B3 B3A3 A3A4 A4B4"/>
    <route id="bg333" edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3C3"/>
    <route id="bg334" edges="B2A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg335" edges="F4F3 F3E3 E3D3"/>
    <route id="bg336" edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2D3"/>
    <route id="bg337" edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg338" edges="D0E0 E0E1 E1D1 D1D0 D0C0 C0C1 C1D1"/>
    <route id="bg339" edges="C0C1 C1B1 B1B2 B2C2"/>
    <route id="bg340" edges="A1A2 A2B2 B2B3 B3A3 A3A2"/>
    <route id="bg341" edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg342" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    <route id="bg343" edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3E3 E3E2"/>
    <route id="bg344" edges="C1D1 D1D2 D2C2"/>
    <route id="bg345" edges="C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg346" edges="E0E1 E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg347" edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    <route id="bg348" edges="E2D2 D2C2 C2B2 B2B1 B1A1"/>
    <route id="bg349" edges="D0C0 C0C1 C1B1 B1B0"/>
    <route id="bg350" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg351" edges="D1D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg352" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg353" edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    <route id="bg354" edges="B4C4 C4C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    <route id="bg355" edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0F0"/>
    <route id="bg356" edges="F3F2 F2E2 E2D2 D2D1 D1C1"/>
    <route id="bg357" edges="E0F0 F0F1 F1F2"/>
    <route id="bg358" edges="C1B1 B1B0 B0C0 C0C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg359" edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    <route id="bg360" edges="B2A2 A2A3 A3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    <route id="bg361" edges="E2D2 D2D1 D1E1 E1E2 E2F2"/>
    <route id="bg362" edges="D0C0 C0C1 C1C2 C2C3 C3B3"/>
    <route id="bg363" edges="A2A3 A3B3 B3B2 B2C2 C2D2 D2D1"/>
    <route id="bg364" edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    <route id="bg365" edges="F2E2 E2E3 E3E4 E4F4"/>
    <route id="bg366" edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    <route id="bg367" edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    <route id="bg368" edges="B4B3 B3C3 C3C2"/>
    <route id="bg369" edges="D3E3 E3F3 F3F2 F2E2 E2E3"/>
    <route id="bg370" edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    <route id="bg371" edges="B3C3 C3C2 C2B2 B2B1 B1A1"/>
    <route id="bg372" edges="F1F2 F2F3 F3E3 E3E2 E2F2 F2F1 F1E1"/>
    <route id="bg373" edges="A1A0 A0B0 B0B1 B1B2 B2B3"/>
    <route id="bg374" edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg375" edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg376" edges="C2C1 C1B1 B1B2 B2C2"/>
    <route id="bg377" edges="B2A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    <route id="bg378" edges="F2E2 E2E3 E3E4 E4D4 D4D3"/>
    <route id="bg379" edges="B3A3 A3A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0D1"/>
    <route id="bg380" edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    <route id="bg381" edges="A3B3 B3B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg382" edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1D1 D1D2"/>
    <route id="bg383" edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2A2"/>
    <route id="bg384" edges="C4D4 D4D3 D3D2 D2E2 E2F2"/>
    <route id="bg385" edges="A4B4 B4B3 B3C3 C3C4"/>
    <route id="bg386" edges="A0B0 B0B1 B1C1 C1C2"/>
    <route id="bg387" edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    <route id="bg388" edges="F3E3 E3E2 E2E1 E1D1 D1D2"/>
    <route id="bg389" edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg390" edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4B4"/>
    <route id="bg391" edges="B2B3 B3B4 B4C4 C4C3 C3B3"/>
    <route id="bg392" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    <route id="bg393" edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg394" edges="B3B4 B4C4 C4D4 D4D3 D3C3 C3C4 C4B4"/>
    <route id="bg395" edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg396" edges="D2C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    <route id="bg397" edges="D3C3 C3C2 C2C1 C1B1"/>
    <route id="bg398" edges="A3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg399" edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    <route id="bg400" edges="C3C4 C4D4 D4D3 D3D2 D2E2 E2E1 E1D1"/>
    <route id="bg401" edges="B0C0 C0C1 C1B1"/>
    <route id="bg402" edges="A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    <route id="bg403" edges="B1C1 C1C2 C2D2 D2E2 E2F2 F2F3"/>
    <route id="bg404" edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    <route id="bg405" edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg406" edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2"/>
    <route id="bg407" edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    <route id="bg408" edges="D3D4 D4E4 E4E3 E3F3 F3F4"/>
    <route id="bg409" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    <route id="bg410" edges="C1C2 C2B2 B2B3 B3A3"/>
    <route id="bg411" edges="C3C2 C2D2 D2D3 D3E3 E3F3 F3F2"/>
    <route id="bg412" edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg413" edges="C3D3 D3E3 E3E4"/>
    <route id="bg414" edges="D3D4 D4C4 C4B4 B4B3 B3C3 C3C4"/>
    <route id="bg415" edges="E0F0 F0F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    <route id="bg416" edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    <route id="bg417" edges="C3C4 C4B4 B4B3 B3A3 A3A4 A4B4"/>
    <route id="bg418" edges="A3A2 A2B2 B2C2 C2C3"/>
    <route id="bg419" edges="D0E0 E0E1 E1D1"/>
    <route id="bg420" edges="F2E2 E2D2 D2D1 D1C1 C1C2"/>
    <route id="bg421" edges="E2F2 F2F3 F3E3 E3E2 E2E1 E1F1"/>
    <route id="bg422" edges="B3A3 A3A2 A2B2 B2B3 B3B4"/>
    <route id="bg423" edges="D3E3 E3E2 E2D2 D2C2 C2C1"/>
    <route id="bg424" edges="B4C4 C4C3 C3D3 D3E3 E3E2"/>
    <route id="bg425" edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg426" edges="E3F3 F3F2 F2E2 E2D2 D2C2"/>
    <route id="bg427" edges="A3A4 A4B4 B4C4 C4D4"/>
    <route id="bg428" edges="D4C4 C4B4 B4B3 B3C3 C3C4"/>
    <route id="bg429" edges="C4C3 C3B3 B3A3 A3A2 A2B2"/>
    <route id="bg430" edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    <route id="bg431" edges="E3E2 E2D2 D2D1 D1C1"/>
    <route id="bg432" edges="E1E2 E2D2 D2D1 D1D0 D0E0 E0F0"/>
    <route id="bg433" edges="E0E1 E1D1 D1C1 C1C0"/>
    <route id="bg434" edges="C3C2 C2D2 D2D1 D1C1"/>
    <route id="bg435" edges="F4E4 E4E3 E3D3"/>
    <route id="bg436" edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3E4"/>
    <route id="bg437" edges="F0F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    <route id="bg438" edges="D2D1 D1C1 C1C0 C0B0 B0B1 B1C1"/>
    <route id="bg439" edges="A0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg440" edges="C2B2 B2B1 B1C1 C1C2 C2D2"/>
    <route id="bg441" edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    <route id="bg442" edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    <route id="bg443" edges="B2C2 C2C1 C1C0 C0B0"/>
    <route id="bg444" edges="E3E4 E4D4 D4D3 D3D2"/>
    <route id="bg445" edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg446" edges="C1D1 D1E1 E1E2 E2D2 D2D1"/>
    <route id="bg447" edges="D1C1 C1C2 C2C3 C3C4 C4B4"/>
    <route id="bg448" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg449" edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg450" edges="E1F1 F1F2 F2E2 E2D2 D2D1 D1D0"/>
    <route id="bg451" edges="A1A0 A0B0 B0B1 B1C1"/>
    <route id="bg452" edges="C4C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg453" edges="D1E1 E1E2 E2D2 D2D3 D3C3"/>
    <route id="bg454" edges="D2C2 C2C1 C1C0 C0B0 B0B1"/>
    <route id="bg455" edges="A3A2 A2A1 A1B1 B1B2"/>
    <route id="bg456" edges="A3B3 B3C3 C3D3 D3E3 E3E4"/>
    <route id="bg457" edges="C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg458" edges="C4C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg459" edges="C4D4 D4D3 D3E3 E3F3"/>
    <route id="bg460" edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    <route id="bg461" edges="C1C0 C0B0 B0B1 B1C1"/>
    <route id="bg462" edges="C3C2 C2C1 C1B1"/>
    <route id="bg463" edges="E0F0 F0F1 F1E1 E1E0"/>
    <route id="bg464" edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    <route id="bg465" edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    <route id="bg466" edges="D3D4 D4C4 C4C3 C3C2 C2B2"/>
    <route id="bg467" edges="C1D1 D1D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg468" edges="A2A1 A1B1 B1C1 C1C0"/>
    <route id="bg469" edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    <route id="bg470" edges="C2B2 B2B3 B3B4 B4C4 C4D4"/>
    <route id="bg471" edges="A3A4 A4B4 B4B3 B3A3 A3A2 A2A1 A1B1 B1B2"/>
    <route id="bg472" edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg473" edges="E2E1 E1F1 F1F2 F2E2"/>
    <route id="bg474" edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg475" edges="B2B3 B3C3 C3C2 C2D2 D2D1 D1C1"/>
    <route id="bg476" edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg477" edges="F2F3 F3E3 E3E4"/>
    <route id="bg478" edges="A4A3 A3B3 B3B2 B2A2 A2A3 A3A4 A4B4"/>
    <route id="bg479" edges="D3D2 D2C2 C2B2 B2B3 B3C3 C3C2"/>
    <route id="bg480" edges="E2D2 D2C2 C2B2 B2B1 B1B0"/>
    <route id="bg481" edges="D3D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg482" edges="C3D3 D3D2 D2C2 C2B2 B2B3"/>
    <route id="bg483" edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    <route id="bg484" edges="A2B2 B2B1 B1B0 B0C0"/>
    <route id="bg485" edges="E2E1 E1D1 D1C1 C1B1"/>
    <route id="bg486" edges="B1B2 B2A2 A2A1 A1B1 B1B0"/>
    <route id="bg487" edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    <route id="bg488" edges="D3D2 D2C2 C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg489" edges="F1E1 E1D1 D1C1 C1C0"/>
    <route id="bg490" edges="E2E3 E3D3 D3C3 C3C2 C2C1 C1D1 D1D2"/>
    <route id="bg491" edges="B4C4 C4C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg492" edges="B3A3 A3A4 A4B4 B4B3 B3B2"/>
    <route id="bg493" edges="F4E4 E4E3 E3E2 E2E1 E1F1 F1F0 F0E0"/>
    <route id="bg494" edges="D2D3 D3C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    <route id="bg495" edges="B1A1 A1A2 A2B2 B2B3"/>
    <route id="bg496" edges="C1D1 D1D2 D2C2 C2C3 C3B3"/>
    <route id="bg497" edges="B1B2 B2C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    <route id="bg498" edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    <route id="bg499" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg500" edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A2 A2B2"/>
    <route id="bg501" edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    <route id="bg502" edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2B2 B2B1"/>
    <route id="bg503" edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg504" edges="C2C1 C1B1 B1B2 B2B3 B3A3"/>
    <route id="bg505" edges="B3A3 A3A2 A2B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    <route id="bg506" edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg507" edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4F4 F4F3"/>
    <route id="bg508" edges="A4A3 A3B3 B3C3 C3D3"/>
    <route id="bg509" edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3E3"/>
    <route id="bg510" edges="C2C3 C3B3 B3B2 B2C2"/>
    <route id="bg511" edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3"/>
    <route id="bg512" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg513" edges="B3B2 B2A2 A2A1"/>
    <route id="bg514" edges="B0C0 C0C1 C1B1 B1B2"/>
    <route id="bg515" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    <route id="bg516" edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1F2"/>
    <route id="bg517" edges="E4E3 E3D3 D3C3 C3C4 C4D4 D4D3"/>
    <route id="bg518" edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg519" edges="E3F3 F3F2 F2F1 F1E1 E1E2 E2F2"/>
    <route id="bg520" edges="C3D3 D3D2 D2C2 C2C3 C3C4 C4D4"/>
    <route id="bg521" edges="C2D2 D2D3 D3E3 E3F3 F3F2"/>
    <route id="bg522" edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4B4"/>
    <route id="bg523" edges="C0D0 D0D1 D1D2 D2D3 D3E3"/>
    <route id="bg524" edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg525" edges="D2D1 D1C1 C1C0 C0D0"/>
    <route id="bg526" edges="A1B1 B1B2 B2B3 B3C3 C3C4 C4B4 B4B3"/>
    <route id="bg527" edges="B1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg528" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3D4"/>
    <route id="bg529" edges="C1C2 C2B2 B2B1 B1C1 C1D1"/>
    <route id="bg530" edges="A2A3 A3B3 B3C3 C3D3 D3D4"/>
    <route id="bg531" edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    <route id="bg532" edges="B3A3 A3A2 A2B2 B2B1 B1A1 A1A2"/>
    <route id="bg533" edges="D4C4 C4C3 C3C2 C2D2 D2E2 E2E3 E3D3"/>
    <route id="bg534" edges="C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg535" edges="B2C2 C2C1 C1B1 B1B0 B0A0 A0A1"/>
    <route id="bg536" edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg537" edges="C1B1 B1B2 B2C2 C2C3 C3B3"/>
    <route id="bg538" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg539" edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg540" edges="F3F2 F2E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    <route id="bg541" edges="F1E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg542" edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg543" edges="B4C4 C4C3 C3B3 B3A3 A3A4 A4B4"/>
    <route id="bg544" edges="A4B4 B4B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg545" edges="A3A2 A2A1 A1B1 B1C1 C1C2 C2B2"/>
    <route id="bg546" edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg547" edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg548" edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg549" edges="F4F3 F3E3 E3D3 D3C3 C3C2"/>
    <route id="bg550" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    <route id="bg551" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    <route id="bg552" edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    <route id="bg553" edges="E3D3 D3C3 C3C4 C4D4"/>
    <route id="bg554" edges="D1D2 D2C2 C2C1 C1B1 B1B2"/>
    <route id="bg555" edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg556" edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    <route id="bg557" edges="E3D3 D3C3 C3C2 C2C1 C1D1"/>
    <route id="bg558" edges="A2A1 A1B1 B1B0 B0A0 A0A1"/>
    <route id="bg559" edges="A1A0 A0B0 B0C0 C0D0 D0E0"/>
    <route id="bg560" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg561" edges="C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg562" edges="B4A4 A4A3 A3A2 A2B2 B2B1"/>
    <route id="bg563" edges="F4E4 E4D4 D4C4 C4C3 C3C2 C2B2 B2B3"/>
    <route id="bg564" edges="F4F3 F3F2 F2E2 E2E3 E3F3 F3F4"/>
    <route id="bg565" edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    <route id="bg566" edges="D3E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    <route id="bg567" edges="F0F1 F1E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg568" edges="C2D2 D2D3 D3D4 D4E4 E4F4"/>
    <route id="bg569" edges="B1B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg570" edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg571" edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg572" edges="C2C3 C3B3 B3A3 A3A2 A2B2 B2B3"/>
    <route id="bg573" edges="E1E0 E0D0 D0D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg574" edges="A0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2"/>
    <route id="bg575" edges="E0D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    <route id="bg576" edges="D0D1 D1E1 E1E0 E0F0 F0F1"/>
    <route id="bg577" edges="C4D4 D4D3 D3D2 D2C2 C2C3"/>
    <route id="bg578" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg579" edges="B0B1 B1C1 C1D1 D1D0 D0C0 C0C1"/>
    <route id="bg580" edges="A1B1 B1B2 B2C2 C2C3"/>
    <route id="bg581" edges="B0B1 B1B2 B2B3 B3B4"/>
    <route id="bg582" edges="D0E0 E0E1 E1E2"/>
    <route id="bg583" edges="D3C3 C3B3 B3B4 B4C4"/>
    <route id="bg584" edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    <route id="bg585" edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    <route id="bg586" edges="A3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg587" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    <route id="bg588" edges="D3C3 C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg589" edges="B3B2 B2B1 B1A1 A1A2 A2B2 B2B3"/>
    <route id="bg590" edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1C0"/>
    <route id="bg591" edges="C4C3 C3C2 C2D2 D2D1"/>
    <route id="bg592" edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4"/>
    <route id="bg593" edges="A0A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg594" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2C3"/>
    <route id="bg595" edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg596" edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    <route id="bg597" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg598" edges="D0D1 D1E1 E1E2"/>
    <route id="bg599" edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D2"/>
</routes>
