<robot>
<![CDATA[ never closed
</robot>
